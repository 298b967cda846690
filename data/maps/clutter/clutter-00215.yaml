format: formation-bench-map/1
name: clutter-00215
bounds: {min: [0, 0], max: [4.95, 11.25]}
obstacles:
  - {center: [1.2, 2.1], size: [0.9, 0.3], yaw: 0}
  - {center: [4.725, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [0.45, 3.225], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [2.325, 4.275], size: [0.15, 1.05], yaw: 0}
  - {center: [2.175, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [4.65, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 5.625], size: [0.6, 0.45], yaw: 0}
  - {center: [0.075, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [1.65, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 6.225], size: [0.45, 0.15], yaw: 0}
  - {center: [4.875, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 8.025], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [2.22526896, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
