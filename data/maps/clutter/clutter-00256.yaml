format: formation-bench-map/1
name: clutter-00256
bounds: {min: [0, 0], max: [5.4, 10.95]}
obstacles:
  - {center: [0.375, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.8, 2.025], size: [1.2, 0.15], yaw: 0}
  - {center: [5.025, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [0.45, 2.55], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 2.7], size: [0.45, 0.9], yaw: 0}
  - {center: [5.1, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [0.225, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 1.05], yaw: 0}
  - {center: [0.375, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [3.15, 4.5], size: [0.6, 0.6], yaw: 0}
  - {center: [2.775, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 6.225], size: [0.3, 1.35], yaw: 0}
  - {center: [1.725, 5.925], size: [0.45, 0.75], yaw: 0}
  - {center: [0.675, 6.375], size: [0.15, 1.35], yaw: 0}
  - {center: [1.275, 6], size: [0.45, 0.6], yaw: 0}
  - {center: [0.45, 6.225], size: [0.3, 0.75], yaw: 0}
  - {center: [2.025, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 6.6], size: [0.3, 0.6], yaw: 0}
  - {center: [1.8, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 7.425], size: [0.15, 1.05], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 7.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.675, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 8.325], size: [0.3, 1.05], yaw: 0}
  - {center: [4.725, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [5.175, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.9, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
goal: {position: [4.380228034, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
