format: formation-bench-map/1
name: clutter-00075
bounds: {min: [0, 0], max: [4.5, 11.25]}
obstacles:
  - {center: [1.05, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 2.325], size: [0.6, 0.45], yaw: 0}
  - {center: [0.3, 2.55], size: [0.3, 0.6], yaw: 0}
  - {center: [2.4, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 2.475], size: [0.9, 0.45], yaw: 0}
  - {center: [0.075, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.15], size: [0.15, 1.5], yaw: 0}
  - {center: [0.675, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 3.525], size: [0.15, 1.65], yaw: 0}
  - {center: [3.825, 2.775], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.075], size: [0.45, 0.45], yaw: 0}
  - {center: [3.9, 3.3], size: [0.3, 0.9], yaw: 0}
  - {center: [1.575, 3.6], size: [0.15, 1.2], yaw: 0}
  - {center: [3.675, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [1.2, 3.75], size: [0.3, 0.9], yaw: 0}
  - {center: [1.725, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 3.45], size: [0.75, 0.3], yaw: 0}
  - {center: [0.975, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 3.675], size: [0.6, 0.15], yaw: 0}
  - {center: [4.275, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 5.175], size: [0.15, 1.65], yaw: 0}
  - {center: [3.225, 5.325], size: [0.15, 1.65], yaw: 0}
  - {center: [3.525, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 6.525], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 7.2], size: [0.3, 1.2], yaw: 0}
  - {center: [1.725, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 7.275], size: [0.15, 1.05], yaw: 0}
  - {center: [2.925, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 7.425], size: [0.45, 0.75], yaw: 0}
  - {center: [4.275, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 8.625], size: [0.45, 0.45], yaw: 0}
  - {center: [0.75, 8.7], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 9.075], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 9.15], size: [0.15, 0.9], yaw: 0}
  - {center: [3.9, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 9.6], size: [0.45, 0.9], yaw: 0}
  - {center: [3.975, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 9.825], size: [0.75, 0.45], yaw: 0}
  - {center: [0.975, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 9.975], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.299219715, 10.65], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
