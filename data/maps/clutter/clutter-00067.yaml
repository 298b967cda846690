format: formation-bench-map/1
name: clutter-00067
bounds: {min: [0, 0], max: [5.4, 11.7]}
obstacles:
  - {center: [0.9, 2.1], size: [1.5, 0.3], yaw: 0}
  - {center: [2.325, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 2.325], size: [0.9, 0.15], yaw: 0}
  - {center: [1.35, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 1.05], yaw: 0}
  - {center: [0.6, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [2.025, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 3], size: [0.3, 0.6], yaw: 0}
  - {center: [3, 3.15], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.55, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [1.05, 3.675], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [4.95, 4.5], size: [0.3, 0.6], yaw: 0}
  - {center: [5.175, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 6.3], size: [0.45, 0.3], yaw: 0}
  - {center: [1.05, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [2.1, 8.25], size: [0.3, 0.6], yaw: 0}
  - {center: [2.475, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.675], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [1.8, 10.425], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [2.452520643, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
