format: formation-bench-map/1
name: clutter-00288
bounds: {min: [0, 0], max: [4.95, 10.65]}
obstacles:
  - {center: [1.2, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.75, 2.025], size: [1.8, 0.15], yaw: 0}
  - {center: [3.6, 2.175], size: [1.5, 0.15], yaw: 0}
  - {center: [3.45, 2.325], size: [1.2, 0.15], yaw: 0}
  - {center: [1.425, 3.225], size: [0.15, 1.35], yaw: 0}
  - {center: [1.275, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 3.9], size: [0.15, 2.4], yaw: 0}
  - {center: [1.8, 3.825], size: [0.3, 1.65], yaw: 0}
  - {center: [3.45, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [3.15, 3.9], size: [0.3, 1.2], yaw: 0}
  - {center: [3.675, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 4.575], size: [0.15, 1.35], yaw: 0}
  - {center: [3.6, 5.175], size: [0.3, 2.25], yaw: 0}
  - {center: [1.425, 4.65], size: [0.15, 0.9], yaw: 0}
  - {center: [3.9, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 4.875], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 5.55], size: [0.15, 1.2], yaw: 0}
  - {center: [3.825, 5.85], size: [0.15, 1.5], yaw: 0}
  - {center: [4.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [1.05, 5.625], size: [0.3, 0.75], yaw: 0}
  - {center: [3.975, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.95, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 6.675], size: [0.3, 0.75], yaw: 0}
  - {center: [3.675, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.6], size: [0.45, 0.3], yaw: 0}
  - {center: [4.575, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [1.65, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 7.725], size: [0.45, 0.45], yaw: 0}
  - {center: [1.95, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9], size: [0.15, 0.9], yaw: 0}
  - {center: [4.125, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 9.075], size: [0.3, 0.75], yaw: 0}
  - {center: [4.725, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.604740323, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
