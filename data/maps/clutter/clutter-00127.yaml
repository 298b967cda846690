format: formation-bench-map/1
name: clutter-00127
bounds: {min: [0, 0], max: [4.8, 10.5]}
obstacles:
  - {center: [4.35, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 2.85], size: [0.15, 0.9], yaw: 0}
  - {center: [0.975, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.9, 2.925], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 3.375], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.175, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 4.275], size: [0.45, 0.15], yaw: 0}
  - {center: [3.3, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 5.025], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 5.325], size: [0.45, 0.15], yaw: 0}
  - {center: [1.575, 5.7], size: [0.45, 0.6], yaw: 0}
  - {center: [3.825, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 6.075], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 6.075], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.975], size: [0.45, 1.05], yaw: 0}
  - {center: [1.5, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [0.75, 7.2], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.125], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.4], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.625], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 8.775], size: [0.75, 0.15], yaw: 0}
  - {center: [2.925, 8.925], size: [0.75, 0.15], yaw: 0}
  - {center: [2.775, 9.075], size: [0.75, 0.15], yaw: 0}
  - {center: [2.7, 9.225], size: [0.6, 0.15], yaw: 0}
  - {center: [4.125, 9.225], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [1.372532688, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
