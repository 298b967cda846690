format: formation-bench-map/1
name: clutter-00192
bounds: {min: [0, 0], max: [4.65, 10.5]}
obstacles:
  - {center: [0.375, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.95, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [4.05, 2.175], size: [0.9, 0.45], yaw: 0}
  - {center: [0.45, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.2, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 2.925], size: [0.9, 0.45], yaw: 0}
  - {center: [0.975, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 3.225], size: [0.6, 0.15], yaw: 0}
  - {center: [0.675, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.1, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 5.625], size: [0.3, 0.45], yaw: 0}
  - {center: [0.9, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [2.475, 5.7], size: [0.45, 0.3], yaw: 0}
  - {center: [3.675, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [1.575, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [4.275, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.525], size: [0.75, 0.45], yaw: 0}
  - {center: [0.975, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.825], size: [0.6, 0.15], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 7.275], size: [0.3, 0.75], yaw: 0}
  - {center: [3.975, 7.125], size: [0.45, 0.45], yaw: 0}
  - {center: [2.775, 7.575], size: [0.15, 1.05], yaw: 0}
  - {center: [3.225, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 7.65], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 7.8], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 8.4], size: [0.15, 1.5], yaw: 0}
  - {center: [3.075, 8.475], size: [0.15, 1.35], yaw: 0}
  - {center: [1.95, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.25, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 8.325], size: [0.45, 0.45], yaw: 0}
  - {center: [2.025, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 8.925], size: [0.6, 0.15], yaw: 0}
  - {center: [0.525, 9.15], size: [0.45, 0.3], yaw: 0}
  - {center: [3.375, 9.075], size: [0.45, 0.15], yaw: 0}
  - {center: [4.125, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [2.248210701, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
