format: formation-bench-map/1
name: clutter-00251
bounds: {min: [0, 0], max: [4.5, 11.4]}
obstacles:
  - {center: [2.775, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.7, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 2.775], size: [0.45, 0.45], yaw: 0}
  - {center: [3.525, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.75, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.675], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 3.975], size: [0.3, 0.75], yaw: 0}
  - {center: [2.85, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3.375, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 4.425], size: [0.3, 1.05], yaw: 0}
  - {center: [2.925, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 4.65], size: [0.45, 0.3], yaw: 0}
  - {center: [4.425, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 5.25], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.1, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [0.525, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 8.85], size: [0.45, 0.3], yaw: 0}
  - {center: [2.775, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 9.825], size: [0.3, 0.75], yaw: 0}
  - {center: [2.775, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 10.05], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [1.452142797, 10.8], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
