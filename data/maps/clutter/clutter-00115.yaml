format: formation-bench-map/1
name: clutter-00115
bounds: {min: [0, 0], max: [5.55, 11.25]}
obstacles:
  - {center: [0.525, 2.775], size: [0.45, 0.75], yaw: 0}
  - {center: [1.575, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.65, 2.775], size: [0.9, 0.15], yaw: 0}
  - {center: [0.225, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.15], size: [0.45, 0.6], yaw: 0}
  - {center: [4.65, 2.925], size: [0.6, 0.15], yaw: 0}
  - {center: [1.875, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 3.075], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.225], size: [0.45, 0.15], yaw: 0}
  - {center: [4.275, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [5.175, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 5.775], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [3.225, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 6.9], size: [0.6, 0.3], yaw: 0}
  - {center: [2.4, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.3, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [1.310953873, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
