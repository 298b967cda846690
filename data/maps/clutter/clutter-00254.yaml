format: formation-bench-map/1
name: clutter-00254
bounds: {min: [0, 0], max: [5.25, 10.95]}
obstacles:
  - {center: [1.875, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.925, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.5, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [0.45, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [2.625, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [2.85, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 4.725], size: [0.15, 0.75], yaw: 0}
  - {center: [4.2, 4.425], size: [0.6, 0.15], yaw: 0}
  - {center: [1.125, 4.65], size: [0.45, 0.3], yaw: 0}
  - {center: [1.575, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.575], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [3.6, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 5.775], size: [0.45, 0.45], yaw: 0}
  - {center: [2.025, 6.15], size: [0.45, 0.3], yaw: 0}
  - {center: [2.775, 6.225], size: [0.45, 0.45], yaw: 0}
  - {center: [1.95, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.6, 7.2], size: [0.3, 1.2], yaw: 0}
  - {center: [1.65, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 7.35], size: [0.15, 1.2], yaw: 0}
  - {center: [0.825, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [1.5, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9], size: [0.45, 0.9], yaw: 0}
  - {center: [0.525, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 9.45], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.9, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 9.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [3.587346767, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
