format: formation-bench-map/1
name: clutter-00161
bounds: {min: [0, 0], max: [5.55, 11.25]}
obstacles:
  - {center: [1.5, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.175, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.1, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.05, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 2.775], size: [0.15, 1.05], yaw: 0}
  - {center: [0.6, 2.625], size: [0.6, 0.45], yaw: 0}
  - {center: [4.425, 2.925], size: [0.15, 1.05], yaw: 0}
  - {center: [0.975, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 4.275], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 4.2], size: [0.45, 0.3], yaw: 0}
  - {center: [0.75, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.35, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 5.625], size: [0.3, 0.45], yaw: 0}
  - {center: [4.5, 5.475], size: [0.6, 0.15], yaw: 0}
  - {center: [0.375, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.9], size: [0.45, 0.3], yaw: 0}
  - {center: [5.325, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [5.1, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [4.5, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 8.175], size: [0.6, 0.45], yaw: 0}
  - {center: [4.875, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 8.55], size: [0.15, 0.9], yaw: 0}
  - {center: [4.575, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.2, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 9.3], size: [0.45, 0.6], yaw: 0}
  - {center: [4.875, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 9.3], size: [0.45, 0.3], yaw: 0}
  - {center: [2.85, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [5.025, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [1.499470463, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
