format: formation-bench-map/1
name: clutter-00144
bounds: {min: [0, 0], max: [5.25, 11.25]}
obstacles:
  - {center: [1.5, 3.3], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 3.6], size: [0.45, 0.3], yaw: 0}
  - {center: [1.575, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 4.575], size: [0.3, 0.75], yaw: 0}
  - {center: [4.425, 4.575], size: [0.45, 0.75], yaw: 0}
  - {center: [2.025, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 4.725], size: [0.15, 0.75], yaw: 0}
  - {center: [4.725, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [4.35, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 8.1], size: [0.6, 0.3], yaw: 0}
  - {center: [2.325, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.45, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 9.675], size: [0.6, 0.75], yaw: 0}
  - {center: [2.175, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [1.788334005, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
