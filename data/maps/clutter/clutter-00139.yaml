format: formation-bench-map/1
name: clutter-00139
bounds: {min: [0, 0], max: [4.5, 11.25]}
obstacles:
  - {center: [0.375, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [0.3, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [2.25, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 5.025], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 7.425], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.3, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9.3], size: [0.6, 0.3], yaw: 0}
  - {center: [3.225, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.346982311, 10.65], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
