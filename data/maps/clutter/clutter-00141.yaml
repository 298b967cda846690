format: formation-bench-map/1
name: clutter-00141
bounds: {min: [0, 0], max: [4.5, 11.4]}
obstacles:
  - {center: [0.975, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6.9], size: [0.15, 0.9], yaw: 0}
  - {center: [0.6, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 9.075], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.848125325, 10.8], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
