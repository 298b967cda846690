format: formation-bench-map/1
name: clutter-00047
bounds: {min: [0, 0], max: [5.4, 10.95]}
obstacles:
  - {center: [0.675, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 2.55], size: [0.9, 0.3], yaw: 0}
  - {center: [2.025, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.775], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.65], size: [0.45, 0.3], yaw: 0}
  - {center: [0.45, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [2.55, 5.4], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 7.875], size: [0.3, 1.05], yaw: 0}
  - {center: [1.425, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 8.625], size: [0.15, 1.05], yaw: 0}
  - {center: [3.375, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.775], size: [0.15, 1.05], yaw: 0}
  - {center: [3.825, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.45], size: [0.45, 0.6], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
goal: {position: [1.969987538, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
