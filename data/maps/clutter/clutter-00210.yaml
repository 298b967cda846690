format: formation-bench-map/1
name: clutter-00210
bounds: {min: [0, 0], max: [5.4, 11.55]}
obstacles:
  - {center: [0.975, 2.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.525], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 6.525], size: [0.3, 1.05], yaw: 0}
  - {center: [4.125, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 6.6], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 8.4], size: [0.75, 0.3], yaw: 0}
  - {center: [1.725, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.35, 8.625], size: [0.6, 0.15], yaw: 0}
  - {center: [1.875, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 9.6], size: [0.3, 0.6], yaw: 0}
  - {center: [0.825, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [3.098279965, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
