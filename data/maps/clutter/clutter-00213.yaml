format: formation-bench-map/1
name: clutter-00213
bounds: {min: [0, 0], max: [5.25, 11.4]}
obstacles:
  - {center: [3.45, 2.325], size: [1.2, 0.75], yaw: 0}
  - {center: [4.125, 2.925], size: [0.15, 1.65], yaw: 0}
  - {center: [4.275, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [4.95, 2.55], size: [0.3, 0.6], yaw: 0}
  - {center: [2.775, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 2.55], size: [0.45, 0.3], yaw: 0}
  - {center: [5.175, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 2.775], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 3.15], size: [0.45, 0.9], yaw: 0}
  - {center: [4.425, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [0.375, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 4.725], size: [0.45, 0.45], yaw: 0}
  - {center: [2.85, 4.875], size: [0.6, 0.45], yaw: 0}
  - {center: [0.225, 5.1], size: [0.45, 0.6], yaw: 0}
  - {center: [1.35, 5.025], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 5.55], size: [0.15, 1.5], yaw: 0}
  - {center: [3.225, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.625], size: [0.15, 1.05], yaw: 0}
  - {center: [1.875, 5.25], size: [0.45, 0.3], yaw: 0}
  - {center: [2.325, 5.775], size: [0.15, 1.35], yaw: 0}
  - {center: [2.7, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 5.7], size: [0.15, 0.9], yaw: 0}
  - {center: [1.425, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 5.925], size: [0.15, 1.35], yaw: 0}
  - {center: [2.625, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [0.3, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [3.45, 6], size: [0.3, 0.6], yaw: 0}
  - {center: [4.725, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 7.275], size: [0.6, 0.45], yaw: 0}
  - {center: [2.925, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 8.55], size: [0.3, 1.2], yaw: 0}
  - {center: [0.825, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.55], size: [0.15, 0.9], yaw: 0}
  - {center: [1.425, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 9.15], size: [0.15, 1.2], yaw: 0}
  - {center: [1.875, 9.3], size: [0.15, 1.2], yaw: 0}
  - {center: [2.7, 8.925], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 9.45], size: [0.6, 1.2], yaw: 0}
  - {center: [2.925, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 10.125], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 10.125], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [3.859007702, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
