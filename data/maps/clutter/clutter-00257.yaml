format: formation-bench-map/1
name: clutter-00257
bounds: {min: [0, 0], max: [5.85, 11.55]}
obstacles:
  - {center: [0.525, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 3.525], size: [0.75, 0.45], yaw: 0}
  - {center: [4.725, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [4.35, 3.825], size: [0.6, 0.15], yaw: 0}
  - {center: [4.425, 3.975], size: [0.45, 0.15], yaw: 0}
  - {center: [5.025, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 4.65], size: [0.3, 0.9], yaw: 0}
  - {center: [1.125, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [1.65, 4.95], size: [0.3, 1.2], yaw: 0}
  - {center: [1.875, 5.025], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 5.025], size: [0.15, 0.75], yaw: 0}
  - {center: [0.6, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [5.175, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [5.175, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 10.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.84, 10], bonus: 10}
goal: {position: [4.379711305, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
