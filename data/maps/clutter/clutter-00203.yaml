format: formation-bench-map/1
name: clutter-00203
bounds: {min: [0, 0], max: [5.4, 11.55]}
obstacles:
  - {center: [1.425, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [5.025, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [5.1, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [3.975, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 3.675], size: [0.15, 1.05], yaw: 0}
  - {center: [3.375, 3.75], size: [0.15, 0.9], yaw: 0}
  - {center: [3.675, 3.825], size: [0.15, 1.05], yaw: 0}
  - {center: [0.975, 3.6], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.9, 3.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.85, 4.125], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.725], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.1], size: [1.05, 0.3], yaw: 0}
  - {center: [3.15, 5.325], size: [0.9, 0.15], yaw: 0}
  - {center: [3.075, 5.475], size: [0.75, 0.15], yaw: 0}
  - {center: [3, 5.625], size: [0.6, 0.15], yaw: 0}
  - {center: [3.15, 5.775], size: [0.6, 0.15], yaw: 0}
  - {center: [4.95, 5.925], size: [0.6, 0.45], yaw: 0}
  - {center: [3.15, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 6.3], size: [0.45, 0.3], yaw: 0}
  - {center: [4.05, 6.6], size: [0.3, 0.6], yaw: 0}
  - {center: [1.875, 6.675], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 6.975], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.575], size: [0.45, 0.45], yaw: 0}
  - {center: [1.2, 7.725], size: [0.6, 0.45], yaw: 0}
  - {center: [2.025, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.1], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.725, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [5.025, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.05, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 8.7], size: [0.3, 0.9], yaw: 0}
  - {center: [4.8, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [5.175, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [3.22416087, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
