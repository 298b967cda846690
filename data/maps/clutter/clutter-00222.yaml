format: formation-bench-map/1
name: clutter-00222
bounds: {min: [0, 0], max: [5.25, 10.65]}
obstacles:
  - {center: [0.825, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [4.875, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 4.8], size: [0.3, 0.9], yaw: 0}
  - {center: [5.025, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 5.625], size: [0.3, 0.75], yaw: 0}
  - {center: [4.425, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [4.8, 7.575], size: [0.3, 0.75], yaw: 0}
  - {center: [4.575, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 9], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 9.15], size: [0.45, 0.6], yaw: 0}
  - {center: [4.275, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [3.060383075, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
