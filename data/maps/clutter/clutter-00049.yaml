format: formation-bench-map/1
name: clutter-00049
bounds: {min: [0, 0], max: [5.1, 10.65]}
obstacles:
  - {center: [4.05, 2.1], size: [1.2, 0.3], yaw: 0}
  - {center: [1.5, 2.7], size: [0.3, 1.2], yaw: 0}
  - {center: [3.975, 2.325], size: [1.05, 0.15], yaw: 0}
  - {center: [1.275, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [3.675, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 3.075], size: [0.15, 1.05], yaw: 0}
  - {center: [3.3, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 4.725], size: [0.15, 1.35], yaw: 0}
  - {center: [2.325, 4.8], size: [0.15, 0.9], yaw: 0}
  - {center: [4.95, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.8, 4.8], size: [0.3, 0.6], yaw: 0}
  - {center: [3.75, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 5.4], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 6], size: [0.15, 0.9], yaw: 0}
  - {center: [3.45, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 6], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 6], size: [0.45, 0.3], yaw: 0}
  - {center: [3.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 7.725], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.2, 8.625], size: [0.3, 0.75], yaw: 0}
  - {center: [0.375, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.075, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.3], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [1.403060111, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
