format: formation-bench-map/1
name: clutter-00289
bounds: {min: [0, 0], max: [4.65, 11.1]}
obstacles:
  - {center: [1.2, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [1.35, 2.4], size: [0.9, 0.6], yaw: 0}
  - {center: [3.75, 2.625], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 2.775], size: [0.75, 0.15], yaw: 0}
  - {center: [2.325, 3.3], size: [0.15, 1.2], yaw: 0}
  - {center: [0.15, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 3.525], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 4.8], size: [0.3, 1.8], yaw: 0}
  - {center: [1.125, 4.275], size: [0.45, 0.45], yaw: 0}
  - {center: [4.125, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.025], size: [0.15, 1.05], yaw: 0}
  - {center: [0.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [1.2, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 6.375], size: [0.3, 1.35], yaw: 0}
  - {center: [3.3, 6.45], size: [0.3, 1.2], yaw: 0}
  - {center: [0.375, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 6.825], size: [0.15, 1.05], yaw: 0}
  - {center: [3.075, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 6.9], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 7.125], size: [0.15, 1.05], yaw: 0}
  - {center: [4.125, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 7.425], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 7.425], size: [0.15, 1.05], yaw: 0}
  - {center: [2.475, 7.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.675, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 9.225], size: [0.6, 0.45], yaw: 0}
  - {center: [3.675, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 9.525], size: [0.3, 0.75], yaw: 0}
  - {center: [3.825, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [3.5735271, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
