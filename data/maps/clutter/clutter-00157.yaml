format: formation-bench-map/1
name: clutter-00157
bounds: {min: [0, 0], max: [5.85, 11.55]}
obstacles:
  - {center: [2.25, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3], size: [0.75, 0.3], yaw: 0}
  - {center: [1.35, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 4.5], size: [0.6, 0.3], yaw: 0}
  - {center: [1.125, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [5.325, 6.45], size: [0.45, 0.3], yaw: 0}
  - {center: [5.625, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 7.05], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 7.95], size: [0.45, 0.3], yaw: 0}
  - {center: [4.875, 7.95], size: [0.75, 0.3], yaw: 0}
  - {center: [2.925, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 8.175], size: [0.6, 0.15], yaw: 0}
  - {center: [4.875, 8.55], size: [0.45, 0.6], yaw: 0}
  - {center: [5.175, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 9.075], size: [0.45, 0.45], yaw: 0}
  - {center: [2.475, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 9.6], size: [0.3, 0.6], yaw: 0}
  - {center: [4.875, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [5.025, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 10.125], size: [0.15, 0.45], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.84, 10], bonus: 10}
goal: {position: [2.764293984, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
