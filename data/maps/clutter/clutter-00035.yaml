format: formation-bench-map/1
name: clutter-00035
bounds: {min: [0, 0], max: [4.95, 10.65]}
obstacles:
  - {center: [1.35, 2.025], size: [1.5, 0.15], yaw: 0}
  - {center: [1.275, 2.175], size: [1.35, 0.15], yaw: 0}
  - {center: [3.675, 2.7], size: [0.15, 1.2], yaw: 0}
  - {center: [1.35, 2.325], size: [1.2, 0.15], yaw: 0}
  - {center: [3.825, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [1.05, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [1.875, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.3, 3.075], size: [0.3, 1.05], yaw: 0}
  - {center: [1.05, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 3], size: [0.6, 0.9], yaw: 0}
  - {center: [4.425, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [0.075, 3.15], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 3.15], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 4.575], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 4.35], size: [0.45, 0.3], yaw: 0}
  - {center: [1.125, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 4.65], size: [0.75, 0.3], yaw: 0}
  - {center: [4.575, 4.8], size: [0.45, 0.6], yaw: 0}
  - {center: [1.8, 4.875], size: [0.6, 0.15], yaw: 0}
  - {center: [0.525, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 5.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.525, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 2.25], yaw: 0}
  - {center: [4.125, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [0.825, 6.375], size: [0.15, 1.95], yaw: 0}
  - {center: [1.725, 6.225], size: [0.15, 1.35], yaw: 0}
  - {center: [0.975, 6.525], size: [0.15, 1.65], yaw: 0}
  - {center: [1.575, 6.375], size: [0.15, 1.35], yaw: 0}
  - {center: [1.875, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.6], size: [0.15, 1.5], yaw: 0}
  - {center: [1.125, 6.6], size: [0.15, 1.5], yaw: 0}
  - {center: [1.425, 6.525], size: [0.15, 1.35], yaw: 0}
  - {center: [3.675, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6.6], size: [0.15, 1.2], yaw: 0}
  - {center: [2.025, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [3.3, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [2.55, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 7.95], size: [0.45, 0.3], yaw: 0}
  - {center: [2.7, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 8.175], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 8.325], size: [0.45, 0.15], yaw: 0}
  - {center: [3.9, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 9], size: [0.45, 0.3], yaw: 0}
  - {center: [0.3, 9.3], size: [0.3, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.848963437, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
