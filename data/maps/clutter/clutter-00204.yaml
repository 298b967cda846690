format: formation-bench-map/1
name: clutter-00204
bounds: {min: [0, 0], max: [4.65, 11.4]}
obstacles:
  - {center: [0.375, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 5.475], size: [0.3, 1.65], yaw: 0}
  - {center: [3.75, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [2.25, 5.7], size: [0.3, 1.8], yaw: 0}
  - {center: [2.775, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.15], size: [0.15, 1.2], yaw: 0}
  - {center: [0.3, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 7.65], size: [0.3, 1.8], yaw: 0}
  - {center: [4.275, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 7.5], size: [0.15, 1.2], yaw: 0}
  - {center: [3.375, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [2.25, 7.575], size: [0.6, 0.15], yaw: 0}
  - {center: [2.325, 7.8], size: [0.45, 0.3], yaw: 0}
  - {center: [3.375, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 9.45], size: [0.15, 1.5], yaw: 0}
  - {center: [2.325, 9.525], size: [0.15, 1.35], yaw: 0}
  - {center: [2.625, 9.6], size: [0.15, 1.2], yaw: 0}
  - {center: [1.05, 9.9], size: [0.6, 0.3], yaw: 0}
  - {center: [2.775, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 10.125], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.787118701, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
