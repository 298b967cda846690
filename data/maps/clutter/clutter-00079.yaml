format: formation-bench-map/1
name: clutter-00079
bounds: {min: [0, 0], max: [4.8, 10.65]}
obstacles:
  - {center: [2.025, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.9, 2.85], size: [0.3, 0.6], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.7], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.45], size: [0.15, 1.5], yaw: 0}
  - {center: [3.825, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 3.6], size: [0.15, 1.5], yaw: 0}
  - {center: [4.05, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 3.675], size: [0.15, 1.35], yaw: 0}
  - {center: [0.975, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.6, 3.975], size: [0.6, 0.45], yaw: 0}
  - {center: [0.225, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 6.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 7.65], size: [0.15, 0.9], yaw: 0}
  - {center: [4.2, 7.65], size: [0.3, 0.9], yaw: 0}
  - {center: [2.475, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 7.8], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.775, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 9.3], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [3.35105346, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
