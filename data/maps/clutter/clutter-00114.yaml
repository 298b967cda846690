format: formation-bench-map/1
name: clutter-00114
bounds: {min: [0, 0], max: [5.1, 11.1]}
obstacles:
  - {center: [3.15, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [4.8, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [1.425, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 2.775], size: [0.3, 0.75], yaw: 0}
  - {center: [1.575, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.375], size: [0.15, 1.35], yaw: 0}
  - {center: [4.875, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 3.6], size: [0.15, 0.9], yaw: 0}
  - {center: [4.575, 3.675], size: [0.15, 1.05], yaw: 0}
  - {center: [4.125, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 4.575], size: [0.15, 1.95], yaw: 0}
  - {center: [4.875, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 4.725], size: [0.45, 0.45], yaw: 0}
  - {center: [4.575, 5.025], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 5.1], size: [0.15, 0.9], yaw: 0}
  - {center: [1.05, 5.25], size: [0.6, 0.9], yaw: 0}
  - {center: [4.275, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 6.3], size: [0.45, 0.6], yaw: 0}
  - {center: [0.225, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 8.7], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 9], size: [0.45, 0.6], yaw: 0}
  - {center: [3.975, 8.925], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [2.53365014, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
