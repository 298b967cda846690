format: formation-bench-map/1
name: clutter-00010
bounds: {min: [0, 0], max: [4.8, 10.8]}
obstacles:
  - {center: [0.825, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.75, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 2.55], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 2.85], size: [0.15, 1.2], yaw: 0}
  - {center: [0.525, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 2.925], size: [0.45, 0.75], yaw: 0}
  - {center: [3.15, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.075, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 5.175], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 5.625], size: [0.15, 1.35], yaw: 0}
  - {center: [3.375, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 5.7], size: [0.15, 1.2], yaw: 0}
  - {center: [2.775, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.7], size: [0.15, 0.9], yaw: 0}
  - {center: [3.225, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.35], size: [0.45, 0.3], yaw: 0}
  - {center: [4.05, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [2.619697618, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
