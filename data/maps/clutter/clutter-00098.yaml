format: formation-bench-map/1
name: clutter-00098
bounds: {min: [0, 0], max: [5.25, 10.95]}
obstacles:
  - {center: [0.975, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.95, 2.85], size: [0.3, 0.9], yaw: 0}
  - {center: [0.825, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 3.375], size: [0.45, 0.45], yaw: 0}
  - {center: [4.725, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [0.825, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 4.275], size: [0.45, 0.15], yaw: 0}
  - {center: [5.025, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 7.425], size: [0.3, 1.35], yaw: 0}
  - {center: [0.375, 7.425], size: [0.15, 1.05], yaw: 0}
  - {center: [1.8, 7.2], size: [0.6, 0.3], yaw: 0}
  - {center: [1.35, 7.425], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 7.575], size: [0.45, 0.45], yaw: 0}
  - {center: [1.725, 7.425], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 7.725], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.9, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 9.075], size: [0.3, 0.75], yaw: 0}
  - {center: [4.725, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.462778751, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
