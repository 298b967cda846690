format: formation-bench-map/1
name: clutter-00066
bounds: {min: [0, 0], max: [4.5, 11.7]}
obstacles:
  - {center: [1.875, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.95], size: [0.45, 0.6], yaw: 0}
  - {center: [0.375, 8.625], size: [0.15, 1.65], yaw: 0}
  - {center: [0.975, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 8.4], size: [0.75, 0.6], yaw: 0}
  - {center: [0.6, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 8.55], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 8.625], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 8.925], size: [0.15, 1.05], yaw: 0}
  - {center: [1.875, 9], size: [0.15, 1.2], yaw: 0}
  - {center: [3.6, 8.775], size: [0.6, 0.15], yaw: 0}
  - {center: [0.675, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 8.925], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 10.425], size: [0.6, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.926743573, 11.1], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
