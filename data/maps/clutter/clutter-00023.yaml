format: formation-bench-map/1
name: clutter-00023
bounds: {min: [0, 0], max: [4.5, 11.1]}
obstacles:
  - {center: [1.875, 2.325], size: [0.45, 0.75], yaw: 0}
  - {center: [4.05, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [2.4, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [1.8, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 3], size: [0.6, 0.6], yaw: 0}
  - {center: [0.225, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.225], size: [0.45, 0.15], yaw: 0}
  - {center: [2.025, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 3.375], size: [0.6, 0.15], yaw: 0}
  - {center: [3.3, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [3.225, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 4.8], size: [0.45, 0.3], yaw: 0}
  - {center: [4.125, 5.85], size: [0.15, 2.1], yaw: 0}
  - {center: [2.025, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.9, 5.4], size: [0.3, 0.9], yaw: 0}
  - {center: [4.275, 5.925], size: [0.15, 1.95], yaw: 0}
  - {center: [2.25, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 6.15], size: [0.45, 0.6], yaw: 0}
  - {center: [3.975, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 8.7], size: [0.45, 0.9], yaw: 0}
  - {center: [1.275, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 9.45], size: [0.3, 0.9], yaw: 0}
  - {center: [0.3, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.7, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.283084024, 10.5], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
