format: formation-bench-map/1
name: clutter-00172
bounds: {min: [0, 0], max: [4.95, 10.95]}
obstacles:
  - {center: [2.25, 2.25], size: [0.3, 0.6], yaw: 0}
  - {center: [1.95, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 2.925], size: [0.15, 1.35], yaw: 0}
  - {center: [1.575, 2.925], size: [0.15, 1.05], yaw: 0}
  - {center: [4.125, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.525], size: [0.45, 1.05], yaw: 0}
  - {center: [1.875, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.5, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 4.125], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 5.625], size: [0.6, 0.45], yaw: 0}
  - {center: [0.975, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.6], size: [0.15, 1.2], yaw: 0}
  - {center: [0.75, 6.3], size: [0.6, 0.3], yaw: 0}
  - {center: [3.675, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.6], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 7.425], size: [0.15, 1.35], yaw: 0}
  - {center: [3.525, 7.575], size: [0.15, 1.35], yaw: 0}
  - {center: [3.375, 7.725], size: [0.15, 1.35], yaw: 0}
  - {center: [2.625, 7.65], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [2.475, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 7.725], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.875], size: [0.45, 0.75], yaw: 0}
  - {center: [0.75, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 8.85], size: [0.6, 0.6], yaw: 0}
  - {center: [3.525, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.869327217, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
