format: formation-bench-map/1
name: clutter-00263
bounds: {min: [0, 0], max: [5.1, 11.4]}
obstacles:
  - {center: [4.575, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 3.675], size: [0.3, 0.75], yaw: 0}
  - {center: [0.3, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [4.5, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [5.025, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.075, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 4.125], size: [0.15, 1.05], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 4.125], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 4.725], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 4.275], size: [0.45, 0.15], yaw: 0}
  - {center: [2.25, 4.425], size: [0.6, 0.15], yaw: 0}
  - {center: [0.825, 4.875], size: [0.15, 0.75], yaw: 0}
  - {center: [2.4, 4.575], size: [0.6, 0.15], yaw: 0}
  - {center: [0.975, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [3.3, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 7.575], size: [0.15, 2.55], yaw: 0}
  - {center: [4.275, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 7.575], size: [0.15, 2.25], yaw: 0}
  - {center: [0.375, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 7.725], size: [0.3, 1.65], yaw: 0}
  - {center: [1.725, 7.725], size: [0.15, 1.35], yaw: 0}
  - {center: [0.9, 7.5], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.9, 8.7], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 9.15], size: [0.15, 1.2], yaw: 0}
  - {center: [1.275, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 9.45], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.09, 10], bonus: 10}
goal: {position: [3.243781232, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
