format: formation-bench-map/1
name: clutter-00092
bounds: {min: [0, 0], max: [5.25, 11.1]}
obstacles:
  - {center: [3.225, 2.85], size: [0.45, 0.6], yaw: 0}
  - {center: [2.925, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 5.25], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 5.4], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 5.55], size: [0.75, 0.3], yaw: 0}
  - {center: [4.875, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [4.65, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 6.375], size: [0.45, 0.45], yaw: 0}
  - {center: [3.675, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.45, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.55], size: [0.45, 0.3], yaw: 0}
  - {center: [3.3, 8.7], size: [0.3, 0.6], yaw: 0}
  - {center: [3.075, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 9.3], size: [0.3, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.118678491, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
