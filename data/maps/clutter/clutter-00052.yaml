format: formation-bench-map/1
name: clutter-00052
bounds: {min: [0, 0], max: [5.25, 10.8]}
obstacles:
  - {center: [0.375, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.575, 2.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 2.625], size: [0.3, 0.75], yaw: 0}
  - {center: [4.425, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 3.225], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 3.825], size: [0.15, 1.35], yaw: 0}
  - {center: [4.5, 3.6], size: [0.3, 0.9], yaw: 0}
  - {center: [3.075, 3.9], size: [0.15, 1.2], yaw: 0}
  - {center: [4.725, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [2.85, 3.975], size: [0.3, 1.05], yaw: 0}
  - {center: [4.275, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.4, 3.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 4.2], size: [0.45, 0.6], yaw: 0}
  - {center: [2.475, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 4.725], size: [0.15, 1.35], yaw: 0}
  - {center: [3.6, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 5.025], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.15, 5.175], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.8, 6.075], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 6.45], size: [0.15, 0.9], yaw: 0}
  - {center: [4.2, 6.6], size: [0.3, 1.2], yaw: 0}
  - {center: [4.425, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [2.175, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 8.55], size: [0.15, 2.1], yaw: 0}
  - {center: [0.225, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 8.625], size: [0.15, 1.95], yaw: 0}
  - {center: [3.375, 8.475], size: [0.15, 1.35], yaw: 0}
  - {center: [4.2, 8.1], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 8.7], size: [0.45, 0.3], yaw: 0}
  - {center: [2.925, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [3.675, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 9.075], size: [0.6, 0.45], yaw: 0}
  - {center: [1.125, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.375], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.692202747, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
