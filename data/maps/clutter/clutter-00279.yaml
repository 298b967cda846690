format: formation-bench-map/1
name: clutter-00279
bounds: {min: [0, 0], max: [5.1, 11.25]}
obstacles:
  - {center: [3.675, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [1.2, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 3.075], size: [0.3, 1.05], yaw: 0}
  - {center: [4.2, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 3], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.45, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 4.125], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 5.25], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 5.925], size: [0.45, 0.75], yaw: 0}
  - {center: [0.9, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 6], size: [0.3, 0.6], yaw: 0}
  - {center: [2.475, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [2.55, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.75, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [4.35, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 9.75], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.09, 10], bonus: 10}
goal: {position: [3.881642355, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
