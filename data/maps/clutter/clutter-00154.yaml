format: formation-bench-map/1
name: clutter-00154
bounds: {min: [0, 0], max: [5.1, 10.5]}
obstacles:
  - {center: [1.2, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.3, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 2.475], size: [0.45, 0.45], yaw: 0}
  - {center: [3.375, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 4.125], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 5.625], size: [0.3, 0.75], yaw: 0}
  - {center: [1.425, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.575], size: [0.15, 1.05], yaw: 0}
  - {center: [4.5, 7.2], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 7.65], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 7.95], size: [0.3, 0.6], yaw: 0}
  - {center: [2.175, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 8.7], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [4.083105825, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
