format: formation-bench-map/1
name: clutter-00008
bounds: {min: [0, 0], max: [5.25, 11.25]}
obstacles:
  - {center: [1.2, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [3.3, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.8, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.15, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [1.65, 2.775], size: [0.3, 0.75], yaw: 0}
  - {center: [4.875, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 3.225], size: [0.6, 0.45], yaw: 0}
  - {center: [1.575, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 3.525], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.9], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [0.9, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 4.05], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 4.125], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 4.425], size: [0.15, 1.05], yaw: 0}
  - {center: [3.825, 4.5], size: [0.15, 1.2], yaw: 0}
  - {center: [3, 4.575], size: [0.3, 1.05], yaw: 0}
  - {center: [3.975, 4.95], size: [0.15, 1.8], yaw: 0}
  - {center: [4.5, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 4.8], size: [0.15, 1.2], yaw: 0}
  - {center: [4.2, 4.875], size: [0.3, 1.35], yaw: 0}
  - {center: [0.225, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 4.875], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.075, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [2.25, 4.725], size: [0.6, 0.45], yaw: 0}
  - {center: [0.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 6.3], size: [0.45, 0.3], yaw: 0}
  - {center: [0.225, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.05], size: [0.15, 1.2], yaw: 0}
  - {center: [1.275, 7.05], size: [0.15, 0.9], yaw: 0}
  - {center: [1.575, 7.2], size: [0.15, 1.2], yaw: 0}
  - {center: [3.525, 6.75], size: [0.45, 0.3], yaw: 0}
  - {center: [1.125, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 7.35], size: [0.15, 1.2], yaw: 0}
  - {center: [3.825, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 7.5], size: [0.15, 1.2], yaw: 0}
  - {center: [3.6, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 7.65], size: [0.45, 0.3], yaw: 0}
  - {center: [2.475, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [4.875, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 9.6], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [3.521973666, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
