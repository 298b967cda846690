format: formation-bench-map/1
name: clutter-00108
bounds: {min: [0, 0], max: [5.25, 10.65]}
obstacles:
  - {center: [1.2, 2.25], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 2.4], size: [0.3, 0.6], yaw: 0}
  - {center: [0.6, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [1.35, 3.525], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.9], size: [0.45, 0.3], yaw: 0}
  - {center: [4.8, 3.9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 4.2], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.95, 6.45], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.275], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 8.025], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [0.225, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 8.55], size: [0.45, 0.3], yaw: 0}
  - {center: [1.8, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 9.15], size: [0.45, 0.3], yaw: 0}
  - {center: [3.9, 9.375], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [3.292689856, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
