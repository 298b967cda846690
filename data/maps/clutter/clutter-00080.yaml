format: formation-bench-map/1
name: clutter-00080
bounds: {min: [0, 0], max: [4.95, 11.7]}
obstacles:
  - {center: [1.05, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 5.4], size: [0.45, 0.3], yaw: 0}
  - {center: [2.4, 5.925], size: [0.3, 1.05], yaw: 0}
  - {center: [2.1, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.175, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [3, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 7.5], size: [0.6, 0.3], yaw: 0}
  - {center: [1.65, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 9.525], size: [0.6, 0.45], yaw: 0}
  - {center: [4.275, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [1.304189963, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
