format: formation-bench-map/1
name: clutter-00273
bounds: {min: [0, 0], max: [5.7, 11.4]}
obstacles:
  - {center: [5.325, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [1.575, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 2.925], size: [0.6, 0.45], yaw: 0}
  - {center: [0.675, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [5.325, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [5.475, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [3.9, 4.2], size: [0.3, 0.9], yaw: 0}
  - {center: [3.525, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 5.1], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.35, 5.55], size: [0.3, 0.6], yaw: 0}
  - {center: [4.575, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [2.175, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [5.4, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.725], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 8.325], size: [0.45, 0.15], yaw: 0}
  - {center: [4.725, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.475], size: [0.45, 0.15], yaw: 0}
  - {center: [3.225, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.075], size: [0.45, 0.15], yaw: 0}
  - {center: [4.65, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 9.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 9.75], size: [0.3, 0.6], yaw: 0}
  - {center: [1.65, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 10.125], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [4.660982955, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
