format: formation-bench-map/1
name: clutter-00277
bounds: {min: [0, 0], max: [4.5, 11.4]}
obstacles:
  - {center: [0.525, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.05, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.75, 2.925], size: [0.3, 0.75], yaw: 0}
  - {center: [3.375, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.075, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.425], size: [0.45, 0.75], yaw: 0}
  - {center: [4.275, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.175], size: [0.45, 0.45], yaw: 0}
  - {center: [0.675, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 6.3], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.15, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [3.75, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 8.4], size: [0.15, 0.9], yaw: 0}
  - {center: [3.675, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 8.55], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.3, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.475, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 9.9], size: [0.3, 0.6], yaw: 0}
  - {center: [1.425, 10.05], size: [0.45, 0.3], yaw: 0}
  - {center: [3.975, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [3.218566048, 10.8], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
