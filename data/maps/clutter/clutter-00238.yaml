format: formation-bench-map/1
name: clutter-00238
bounds: {min: [0, 0], max: [5.1, 10.95]}
obstacles:
  - {center: [1.95, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.8, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 4.8], size: [0.6, 0.3], yaw: 0}
  - {center: [0.6, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [2.325, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.45, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 6.225], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 6.675], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 6.45], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 6.525], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.425], size: [0.75, 0.15], yaw: 0}
  - {center: [2.625, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [4.95, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 7.575], size: [0.6, 0.15], yaw: 0}
  - {center: [1.875, 7.8], size: [0.45, 0.3], yaw: 0}
  - {center: [2.7, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 8.925], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [2.13500884, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
