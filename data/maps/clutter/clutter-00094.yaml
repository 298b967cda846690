format: formation-bench-map/1
name: clutter-00094
bounds: {min: [0, 0], max: [5.85, 10.5]}
obstacles:
  - {center: [4.65, 2.475], size: [0.6, 1.05], yaw: 0}
  - {center: [0.375, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [0.225, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 3.075], size: [0.45, 0.15], yaw: 0}
  - {center: [4.5, 3.525], size: [0.3, 0.75], yaw: 0}
  - {center: [1.275, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [3.825, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 7.575], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 7.875], size: [0.15, 1.05], yaw: 0}
  - {center: [1.425, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.4], size: [0.45, 0.3], yaw: 0}
  - {center: [5.4, 8.55], size: [0.3, 0.6], yaw: 0}
  - {center: [5.175, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [5.625, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 9.225], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [2.925143224, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
