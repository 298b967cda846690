format: formation-bench-map/1
name: clutter-00152
bounds: {min: [0, 0], max: [5.4, 10.8]}
obstacles:
  - {center: [3.15, 2.25], size: [0.6, 0.6], yaw: 0}
  - {center: [3.525, 2.775], size: [0.15, 1.35], yaw: 0}
  - {center: [2.775, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 2.7], size: [0.45, 0.6], yaw: 0}
  - {center: [0.375, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 2.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.3, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [1.425, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.65, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [4.875, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.05], size: [0.45, 0.3], yaw: 0}
  - {center: [2.175, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [1.95, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 7.65], size: [0.3, 0.6], yaw: 0}
  - {center: [2.775, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 8.1], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.65, 8.55], size: [0.6, 0.6], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 8.925], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
goal: {position: [2.375893334, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
