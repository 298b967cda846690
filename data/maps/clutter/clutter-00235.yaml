format: formation-bench-map/1
name: clutter-00235
bounds: {min: [0, 0], max: [4.65, 11.4]}
obstacles:
  - {center: [2.475, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.575], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [0.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [2.85, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.725], size: [0.15, 1.05], yaw: 0}
  - {center: [3.675, 7.8], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 10.125], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [2.378707476, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
