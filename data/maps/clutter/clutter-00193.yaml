format: formation-bench-map/1
name: clutter-00193
bounds: {min: [0, 0], max: [5.25, 10.95]}
obstacles:
  - {center: [5.025, 2.175], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 7.95], size: [0.45, 0.6], yaw: 0}
  - {center: [4.35, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [4.126278349, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
