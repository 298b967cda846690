format: formation-bench-map/1
name: clutter-00121
bounds: {min: [0, 0], max: [4.95, 11.25]}
obstacles:
  - {center: [4.125, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.05, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [1.425, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 3.6], size: [0.45, 0.6], yaw: 0}
  - {center: [0.375, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 4.725], size: [0.45, 0.75], yaw: 0}
  - {center: [1.125, 5.7], size: [0.15, 2.4], yaw: 0}
  - {center: [1.725, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 5.325], size: [0.15, 1.35], yaw: 0}
  - {center: [0.825, 5.325], size: [0.15, 1.05], yaw: 0}
  - {center: [0.675, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [1.35, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 5.85], size: [0.3, 1.2], yaw: 0}
  - {center: [1.275, 6], size: [0.15, 1.5], yaw: 0}
  - {center: [2.7, 5.625], size: [0.3, 0.75], yaw: 0}
  - {center: [4.275, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 6.15], size: [0.15, 1.2], yaw: 0}
  - {center: [2.325, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.65, 6.075], size: [0.3, 0.75], yaw: 0}
  - {center: [1.875, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.975], size: [0.15, 1.65], yaw: 0}
  - {center: [0.9, 6.675], size: [0.3, 0.75], yaw: 0}
  - {center: [0.525, 7.125], size: [0.15, 1.35], yaw: 0}
  - {center: [1.575, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 7.275], size: [0.15, 1.05], yaw: 0}
  - {center: [4.2, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 7.95], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [0.975, 8.85], size: [0.15, 1.2], yaw: 0}
  - {center: [0.825, 9], size: [0.15, 1.2], yaw: 0}
  - {center: [4.575, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.3], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 9.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 9.9], size: [0.45, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [1.705904713, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
