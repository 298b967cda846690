format: formation-bench-map/1
name: clutter-00156
bounds: {min: [0, 0], max: [5.25, 11.4]}
obstacles:
  - {center: [2.025, 2.55], size: [0.45, 1.2], yaw: 0}
  - {center: [4.275, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.65, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 2.55], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [5.025, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [5.175, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.6], size: [0.15, 1.2], yaw: 0}
  - {center: [1.575, 3.675], size: [0.15, 1.35], yaw: 0}
  - {center: [4.725, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 3.75], size: [0.15, 1.2], yaw: 0}
  - {center: [1.875, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [3.375, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 4.125], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 4.8], size: [0.15, 1.8], yaw: 0}
  - {center: [5.025, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 4.8], size: [0.15, 1.5], yaw: 0}
  - {center: [4.425, 4.65], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [2.625, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [3.6, 4.725], size: [0.6, 0.45], yaw: 0}
  - {center: [2.475, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.25], size: [0.15, 0.9], yaw: 0}
  - {center: [1.95, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [5.025, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 6.075], size: [0.45, 1.05], yaw: 0}
  - {center: [2.025, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.7, 6.075], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 6.375], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [3.975, 8.625], size: [0.15, 1.05], yaw: 0}
  - {center: [4.2, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.5, 9.9], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 10.05], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [3.775505667, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
