format: formation-bench-map/1
name: clutter-00078
bounds: {min: [0, 0], max: [5.4, 11.7]}
obstacles:
  - {center: [0.825, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.8, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [5.175, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [0.9, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [4.8, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [0.375, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.95, 3.075], size: [0.3, 0.75], yaw: 0}
  - {center: [0.225, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [5.175, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 3.75], size: [0.15, 1.2], yaw: 0}
  - {center: [4.425, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 3.75], size: [0.15, 0.9], yaw: 0}
  - {center: [1.725, 3.75], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 4.2], size: [0.3, 0.6], yaw: 0}
  - {center: [2.175, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 5.325], size: [0.45, 0.15], yaw: 0}
  - {center: [2.775, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.75], size: [0.15, 1.2], yaw: 0}
  - {center: [0.225, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 6.9], size: [0.15, 1.2], yaw: 0}
  - {center: [0.75, 6.975], size: [0.3, 1.05], yaw: 0}
  - {center: [4.65, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.075, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 7.125], size: [1.35, 0.45], yaw: 0}
  - {center: [4.5, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 7.425], size: [0.75, 0.15], yaw: 0}
  - {center: [3.225, 7.425], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 7.65], size: [0.6, 0.3], yaw: 0}
  - {center: [4.425, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 8.25], size: [0.3, 0.9], yaw: 0}
  - {center: [1.275, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [3.15, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [0.45, 8.925], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 8.85], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 9.375], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 9.675], size: [0.45, 0.75], yaw: 0}
  - {center: [2.175, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 10.2], size: [0.3, 0.6], yaw: 0}
  - {center: [0.225, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.45, 10.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [4.29295493, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
