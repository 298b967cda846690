format: formation-bench-map/1
name: clutter-00147
bounds: {min: [0, 0], max: [4.65, 10.5]}
obstacles:
  - {center: [0.9, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [0.75, 2.4], size: [0.6, 0.6], yaw: 0}
  - {center: [4.125, 2.475], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 3.075], size: [0.3, 0.75], yaw: 0}
  - {center: [2.775, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 3.375], size: [0.15, 1.05], yaw: 0}
  - {center: [1.725, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [3.45, 3.375], size: [0.9, 0.45], yaw: 0}
  - {center: [1.875, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.2], size: [0.45, 0.3], yaw: 0}
  - {center: [0.45, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 4.425], size: [0.6, 0.15], yaw: 0}
  - {center: [4.05, 4.65], size: [0.6, 0.3], yaw: 0}
  - {center: [4.05, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [1.875, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 6.3], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 7.125], size: [0.45, 0.45], yaw: 0}
  - {center: [0.225, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 7.35], size: [0.45, 0.6], yaw: 0}
  - {center: [2.925, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [3.3, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.5, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 9.15], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [1.487112952, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
