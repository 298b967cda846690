format: formation-bench-map/1
name: clutter-00293
bounds: {min: [0, 0], max: [5.4, 11.55]}
obstacles:
  - {center: [2.25, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [4.05, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [0.675, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.45, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [1.2, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 4.575], size: [0.15, 1.35], yaw: 0}
  - {center: [1.575, 4.725], size: [0.15, 1.35], yaw: 0}
  - {center: [1.875, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 4.95], size: [0.15, 1.2], yaw: 0}
  - {center: [4.275, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.1], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 5.55], size: [0.3, 0.6], yaw: 0}
  - {center: [4.725, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.3, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 6.825], size: [0.45, 0.15], yaw: 0}
  - {center: [1.65, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [3.3, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [0.3, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 8.25], size: [0.15, 1.8], yaw: 0}
  - {center: [1.2, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [0.6, 8.85], size: [0.3, 0.9], yaw: 0}
  - {center: [4.275, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.8, 9.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.6, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [4.03880696, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
