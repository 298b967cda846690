format: formation-bench-map/1
name: clutter-00244
bounds: {min: [0, 0], max: [5.55, 10.8]}
obstacles:
  - {center: [1.8, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 2.25], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 2.4], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.9, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 2.475], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 3.3], size: [0.6, 0.3], yaw: 0}
  - {center: [0.975, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [4.275, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [3.45, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 4.65], size: [0.3, 1.2], yaw: 0}
  - {center: [4.725, 4.65], size: [0.15, 0.9], yaw: 0}
  - {center: [5.175, 4.725], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 4.65], size: [0.75, 0.6], yaw: 0}
  - {center: [3.825, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 5.1], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.075, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 5.775], size: [0.15, 1.05], yaw: 0}
  - {center: [5.025, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.2, 5.85], size: [0.6, 0.6], yaw: 0}
  - {center: [2.7, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.225], size: [0.45, 0.15], yaw: 0}
  - {center: [0.9, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [1.2, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [1.8, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 8.4], size: [0.3, 1.2], yaw: 0}
  - {center: [3.825, 8.475], size: [0.15, 1.05], yaw: 0}
  - {center: [3.675, 8.625], size: [0.15, 1.05], yaw: 0}
  - {center: [3.525, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 9.525], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [2.011137889, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
