format: formation-bench-map/1
name: clutter-00218
bounds: {min: [0, 0], max: [5.25, 11.1]}
obstacles:
  - {center: [1.575, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [0.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 3.45], size: [0.15, 1.2], yaw: 0}
  - {center: [1.575, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 3.675], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 3.9], size: [0.75, 0.3], yaw: 0}
  - {center: [2.4, 4.125], size: [0.6, 0.15], yaw: 0}
  - {center: [4.725, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 4.95], size: [0.15, 0.9], yaw: 0}
  - {center: [2.625, 5.325], size: [0.15, 1.35], yaw: 0}
  - {center: [2.925, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 5.7], size: [0.3, 0.6], yaw: 0}
  - {center: [2.325, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 6.15], size: [0.15, 1.2], yaw: 0}
  - {center: [2.775, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 6.3], size: [0.15, 0.9], yaw: 0}
  - {center: [5.1, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.425, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.6], size: [0.15, 0.9], yaw: 0}
  - {center: [5.025, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [1.425, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.75, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 7.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.425], size: [0.45, 0.15], yaw: 0}
  - {center: [3.225, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 8.775], size: [0.45, 0.45], yaw: 0}
  - {center: [4.2, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 9.45], size: [0.3, 0.9], yaw: 0}
  - {center: [1.125, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 9.75], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.416139693, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
