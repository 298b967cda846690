format: formation-bench-map/1
name: clutter-00117
bounds: {min: [0, 0], max: [5.7, 10.65]}
obstacles:
  - {center: [5.25, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [1.5, 2.4], size: [0.3, 0.6], yaw: 0}
  - {center: [5.625, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [0.45, 2.85], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.075, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.25, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [5.475, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 6.15], size: [0.15, 1.8], yaw: 0}
  - {center: [1.275, 6.375], size: [0.15, 1.65], yaw: 0}
  - {center: [0.9, 5.85], size: [0.6, 0.3], yaw: 0}
  - {center: [5.325, 6.45], size: [0.15, 1.2], yaw: 0}
  - {center: [0.975, 6.15], size: [0.45, 0.3], yaw: 0}
  - {center: [3.075, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 6.375], size: [0.15, 0.75], yaw: 0}
  - {center: [1.05, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [5.1, 7.275], size: [0.6, 0.15], yaw: 0}
  - {center: [5.025, 7.425], size: [0.45, 0.15], yaw: 0}
  - {center: [0.9, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [5.175, 7.575], size: [0.45, 0.15], yaw: 0}
  - {center: [5.175, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [5.325, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [5.175, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [5.475, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.1, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [4.28875719, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
