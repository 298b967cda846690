format: formation-bench-map/1
name: clutter-00030
bounds: {min: [0, 0], max: [5.7, 10.5]}
obstacles:
  - {center: [2.25, 2.175], size: [0.6, 0.45], yaw: 0}
  - {center: [4.8, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 1.05], yaw: 0}
  - {center: [2.625, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [2.1, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 3.525], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.425], size: [0.3, 0.75], yaw: 0}
  - {center: [2.325, 4.275], size: [0.45, 0.45], yaw: 0}
  - {center: [3.975, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.275], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [1.95, 4.5], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 4.575], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 1.05], yaw: 0}
  - {center: [2.4, 6.15], size: [0.3, 0.9], yaw: 0}
  - {center: [0.225, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 6.375], size: [0.15, 1.05], yaw: 0}
  - {center: [2.625, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 6.525], size: [0.15, 1.05], yaw: 0}
  - {center: [2.85, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 6.675], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 7.65], size: [0.3, 0.6], yaw: 0}
  - {center: [2.175, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 7.95], size: [0.45, 0.3], yaw: 0}
  - {center: [5.175, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [1.8, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.875, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.225], size: [0.75, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [4.096709868, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
