format: formation-bench-map/1
name: clutter-00004
bounds: {min: [0, 0], max: [4.65, 11.25]}
obstacles:
  - {center: [3.45, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 4.275], size: [0.3, 0.45], yaw: 0}
  - {center: [2.175, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.95], size: [0.45, 0.3], yaw: 0}
  - {center: [4.05, 5.55], size: [0.3, 0.9], yaw: 0}
  - {center: [4.275, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.4], size: [0.15, 1.2], yaw: 0}
  - {center: [0.525, 8.475], size: [0.15, 1.05], yaw: 0}
  - {center: [0.225, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.025993656, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
