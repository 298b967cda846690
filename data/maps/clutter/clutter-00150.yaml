format: formation-bench-map/1
name: clutter-00150
bounds: {min: [0, 0], max: [5.4, 10.65]}
obstacles:
  - {center: [4.65, 2.175], size: [0.6, 0.45], yaw: 0}
  - {center: [5.1, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [5.325, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [4.725, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.075, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 3], size: [0.3, 0.9], yaw: 0}
  - {center: [1.425, 3.6], size: [0.15, 1.8], yaw: 0}
  - {center: [1.875, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.975], size: [0.15, 1.05], yaw: 0}
  - {center: [2.925, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 4.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 4.95], size: [0.3, 0.6], yaw: 0}
  - {center: [0.225, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 6], size: [0.3, 0.9], yaw: 0}
  - {center: [2.475, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.375], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.9], size: [0.45, 0.3], yaw: 0}
  - {center: [0.225, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.45, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 8.175], size: [0.3, 1.05], yaw: 0}
  - {center: [5.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 8.325], size: [0.15, 1.05], yaw: 0}
  - {center: [1.125, 8.475], size: [0.15, 1.05], yaw: 0}
  - {center: [2.475, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
goal: {position: [1.72067331, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
