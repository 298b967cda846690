format: formation-bench-map/1
name: clutter-00261
bounds: {min: [0, 0], max: [5.85, 10.8]}
obstacles:
  - {center: [3.3, 2.175], size: [0.6, 0.45], yaw: 0}
  - {center: [4.125, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [2.925, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.55, 2.7], size: [0.3, 0.9], yaw: 0}
  - {center: [1.125, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [4.05, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [5.775, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [5.175, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [5.475, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 4.275], size: [0.15, 1.05], yaw: 0}
  - {center: [1.35, 5.175], size: [0.3, 2.55], yaw: 0}
  - {center: [5.025, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [5.325, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 5.25], size: [0.15, 2.4], yaw: 0}
  - {center: [1.575, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 5.475], size: [0.15, 1.95], yaw: 0}
  - {center: [0.825, 5.775], size: [0.15, 1.35], yaw: 0}
  - {center: [1.575, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [5.4, 5.85], size: [0.3, 0.6], yaw: 0}
  - {center: [5.175, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [5.625, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.75], size: [0.15, 1.2], yaw: 0}
  - {center: [3.675, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 1.05], yaw: 0}
  - {center: [3.525, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [5.475, 8.4], size: [0.45, 0.6], yaw: 0}
  - {center: [3.675, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 8.625], size: [0.15, 0.75], yaw: 0}
  - {center: [5.775, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [5.4, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 9.075], size: [0.45, 0.45], yaw: 0}
  - {center: [5.325, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [2.58855271, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
