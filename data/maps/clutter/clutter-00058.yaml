format: formation-bench-map/1
name: clutter-00058
bounds: {min: [0, 0], max: [5.85, 11.1]}
obstacles:
  - {center: [5.4, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [5.175, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 3.6], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 3.3], size: [0.45, 0.3], yaw: 0}
  - {center: [4.425, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.425, 6.375], size: [0.15, 0.75], yaw: 0}
  - {center: [1.2, 6.525], size: [0.3, 0.75], yaw: 0}
  - {center: [0.975, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 7.275], size: [0.45, 0.75], yaw: 0}
  - {center: [4.95, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [5.625, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.9, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.65, 7.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.2, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [3.375, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.325], size: [0.45, 0.45], yaw: 0}
  - {center: [3.675, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [3.9, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [3.647523042, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
