format: formation-bench-map/1
name: clutter-00143
bounds: {min: [0, 0], max: [5.85, 11.1]}
obstacles:
  - {center: [0.525, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.25, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.75, 2.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 3.075], size: [0.45, 0.15], yaw: 0}
  - {center: [1.35, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [4.8, 3.975], size: [0.3, 0.75], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 4.2], size: [0.15, 0.9], yaw: 0}
  - {center: [5.175, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 4.95], size: [0.3, 0.6], yaw: 0}
  - {center: [3.825, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.475], size: [0.15, 1.05], yaw: 0}
  - {center: [3.525, 5.625], size: [0.15, 1.05], yaw: 0}
  - {center: [3.375, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 7.875], size: [0.3, 0.75], yaw: 0}
  - {center: [1.125, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 9.15], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [4.819065665, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
