format: formation-bench-map/1
name: clutter-00029
bounds: {min: [0, 0], max: [5.25, 11.7]}
obstacles:
  - {center: [2.475, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.2, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [1.575, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.875, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [1.616385429, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
