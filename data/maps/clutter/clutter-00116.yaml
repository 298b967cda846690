format: formation-bench-map/1
name: clutter-00116
bounds: {min: [0, 0], max: [5.7, 11.85]}
obstacles:
  - {center: [0.3, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.95, 2.475], size: [0.3, 0.75], yaw: 0}
  - {center: [4.725, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [5.25, 4.125], size: [0.6, 0.15], yaw: 0}
  - {center: [5.1, 4.275], size: [0.6, 0.15], yaw: 0}
  - {center: [1.5, 4.575], size: [0.3, 0.45], yaw: 0}
  - {center: [4.875, 4.425], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [5.25, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 6.45], size: [0.15, 0.9], yaw: 0}
  - {center: [1.8, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [5.175, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [3.45, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.475], size: [0.45, 0.15], yaw: 0}
  - {center: [2.325, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [5.475, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [4.480576782, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
