format: formation-bench-map/1
name: clutter-00038
bounds: {min: [0, 0], max: [5.1, 10.5]}
obstacles:
  - {center: [1.275, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 3.075], size: [0.6, 0.45], yaw: 0}
  - {center: [3.525, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.45], size: [0.45, 0.3], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.85, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [2.325, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.425], size: [0.75, 0.45], yaw: 0}
  - {center: [4.425, 4.875], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 4.725], size: [0.6, 0.15], yaw: 0}
  - {center: [0.225, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 4.95], size: [0.45, 0.3], yaw: 0}
  - {center: [4.2, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 6.225], size: [0.3, 0.75], yaw: 0}
  - {center: [2.1, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 6.225], size: [0.45, 0.15], yaw: 0}
  - {center: [1.65, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.45], size: [0.45, 0.3], yaw: 0}
  - {center: [3.825, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.8, 9], size: [0.3, 0.6], yaw: 0}
  - {center: [1.05, 9.15], size: [0.6, 0.3], yaw: 0}
  - {center: [2.025, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.8, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [3.221548113, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
