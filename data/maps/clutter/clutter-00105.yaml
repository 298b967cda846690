format: formation-bench-map/1
name: clutter-00105
bounds: {min: [0, 0], max: [5.1, 10.95]}
obstacles:
  - {center: [3.075, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [0.6, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 2.7], size: [0.6, 0.3], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 3.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.75, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3.15, 3.9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 1.05], yaw: 0}
  - {center: [3.075, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 5.475], size: [0.15, 2.55], yaw: 0}
  - {center: [2.475, 4.275], size: [0.45, 0.15], yaw: 0}
  - {center: [0.825, 5.55], size: [0.15, 2.4], yaw: 0}
  - {center: [2.4, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [1.35, 4.725], size: [0.9, 0.45], yaw: 0}
  - {center: [2.175, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 4.65], size: [0.45, 0.3], yaw: 0}
  - {center: [1.875, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [2.1, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 5.025], size: [0.6, 0.15], yaw: 0}
  - {center: [3.675, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.075], size: [0.15, 1.35], yaw: 0}
  - {center: [0.975, 5.925], size: [0.15, 1.05], yaw: 0}
  - {center: [3, 7.2], size: [0.3, 0.9], yaw: 0}
  - {center: [3.6, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 7.5], size: [0.3, 0.6], yaw: 0}
  - {center: [3.3, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 8.85], size: [1.05, 0.3], yaw: 0}
  - {center: [2.325, 9.075], size: [0.75, 0.15], yaw: 0}
  - {center: [2.55, 9.225], size: [0.6, 0.15], yaw: 0}
  - {center: [4.125, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 9.375], size: [0.45, 0.15], yaw: 0}
  - {center: [4.35, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 9.6], size: [0.3, 0.3], yaw: 0}
  - {center: [4.425, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [4.054212803, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
