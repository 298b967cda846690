format: formation-bench-map/1
name: clutter-00241
bounds: {min: [0, 0], max: [5.55, 11.25]}
obstacles:
  - {center: [1.05, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [5.1, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [1.05, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [5.025, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 3.375], size: [0.45, 0.45], yaw: 0}
  - {center: [4.8, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [0.75, 3.675], size: [0.3, 0.75], yaw: 0}
  - {center: [1.575, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.8], size: [0.45, 0.3], yaw: 0}
  - {center: [3.075, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 5.4], size: [0.15, 1.2], yaw: 0}
  - {center: [5.175, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.3, 5.325], size: [0.3, 0.75], yaw: 0}
  - {center: [4.35, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 5.1], size: [0.45, 0.3], yaw: 0}
  - {center: [3.525, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.75, 5.4], size: [0.3, 0.3], yaw: 0}
  - {center: [4.8, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 8.1], size: [0.9, 0.3], yaw: 0}
  - {center: [0.525, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 8.25], size: [0.75, 0.3], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 8.475], size: [0.75, 0.15], yaw: 0}
  - {center: [0.9, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [1.8, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [4.2, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [4.35, 9.6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.875, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 9.9], size: [0.6, 0.3], yaw: 0}
  - {center: [0.6, 9.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [3.849169215, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
