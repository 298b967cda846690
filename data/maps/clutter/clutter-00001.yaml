format: formation-bench-map/1
name: clutter-00001
bounds: {min: [0, 0], max: [4.5, 11.1]}
obstacles:
  - {center: [3.975, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.65, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 2.7], size: [0.45, 0.9], yaw: 0}
  - {center: [3.525, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.2], size: [0.75, 0.6], yaw: 0}
  - {center: [1.875, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 4.5], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 4.5], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 4.35], size: [0.45, 0.3], yaw: 0}
  - {center: [3.225, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 5.1], size: [0.9, 0.3], yaw: 0}
  - {center: [4.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 6], size: [0.6, 0.6], yaw: 0}
  - {center: [3.9, 5.925], size: [0.6, 0.45], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 6.225], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 6.375], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 7.125], size: [0.6, 0.45], yaw: 0}
  - {center: [4.125, 7.2], size: [0.45, 0.6], yaw: 0}
  - {center: [2.325, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 9.375], size: [0.6, 0.15], yaw: 0}
  - {center: [1.125, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 9.525], size: [1.2, 0.15], yaw: 0}
  - {center: [0.525, 9.75], size: [0.45, 0.3], yaw: 0}
  - {center: [3.675, 9.675], size: [1.05, 0.15], yaw: 0}
  - {center: [0.825, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.42401167, 10.5], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
