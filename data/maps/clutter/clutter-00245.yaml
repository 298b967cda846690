format: formation-bench-map/1
name: clutter-00245
bounds: {min: [0, 0], max: [5.25, 11.85]}
obstacles:
  - {center: [3.975, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.075], size: [0.45, 0.45], yaw: 0}
  - {center: [3.225, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 6.825], size: [0.45, 0.45], yaw: 0}
  - {center: [1.5, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [0.675, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 9.525], size: [0.3, 0.75], yaw: 0}
  - {center: [3.675, 9.75], size: [0.15, 0.9], yaw: 0}
  - {center: [4.125, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 9.9], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [4.8, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [2.600903604, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
