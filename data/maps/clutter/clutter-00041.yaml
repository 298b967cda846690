format: formation-bench-map/1
name: clutter-00041
bounds: {min: [0, 0], max: [4.95, 11.7]}
obstacles:
  - {center: [3.6, 2.325], size: [0.6, 0.75], yaw: 0}
  - {center: [3.975, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.6, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [4.05, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [3.825, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [2.85, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 9.3], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 9.525], size: [0.15, 0.45], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [1.031775574, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
