format: formation-bench-map/1
name: clutter-00282
bounds: {min: [0, 0], max: [4.95, 11.25]}
obstacles:
  - {center: [0.675, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.025, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 2.25], size: [0.45, 0.6], yaw: 0}
  - {center: [0.675, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 4.275], size: [0.15, 1.05], yaw: 0}
  - {center: [1.125, 4.35], size: [0.15, 0.9], yaw: 0}
  - {center: [1.5, 4.425], size: [0.6, 0.75], yaw: 0}
  - {center: [4.5, 4.275], size: [0.9, 0.45], yaw: 0}
  - {center: [1.875, 4.65], size: [0.15, 0.9], yaw: 0}
  - {center: [3.225, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 4.575], size: [0.75, 0.15], yaw: 0}
  - {center: [0.825, 5.55], size: [0.15, 1.8], yaw: 0}
  - {center: [3.375, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 5.55], size: [0.3, 1.5], yaw: 0}
  - {center: [1.725, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 5.625], size: [0.15, 1.65], yaw: 0}
  - {center: [3.525, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 5.4], size: [0.3, 0.9], yaw: 0}
  - {center: [0.975, 5.625], size: [0.15, 1.35], yaw: 0}
  - {center: [2.175, 5.775], size: [0.15, 1.65], yaw: 0}
  - {center: [2.4, 5.775], size: [0.3, 1.35], yaw: 0}
  - {center: [0.075, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 6], size: [0.3, 0.9], yaw: 0}
  - {center: [4.275, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 8.025], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [3.9, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [3.75, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 9], size: [0.3, 0.3], yaw: 0}
  - {center: [4.2, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [3.944069907, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
