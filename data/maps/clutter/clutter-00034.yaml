format: formation-bench-map/1
name: clutter-00034
bounds: {min: [0, 0], max: [5.25, 10.5]}
obstacles:
  - {center: [0.675, 2.25], size: [0.45, 0.6], yaw: 0}
  - {center: [2.55, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [0.75, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 3.3], size: [0.6, 0.6], yaw: 0}
  - {center: [1.875, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 3.45], size: [0.45, 0.3], yaw: 0}
  - {center: [4.125, 3.45], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [3.45, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.05, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 5.775], size: [0.15, 1.05], yaw: 0}
  - {center: [1.875, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [2.025, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.45, 6.375], size: [0.6, 0.45], yaw: 0}
  - {center: [0.825, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [1.425, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 8.1], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.775], size: [0.15, 1.05], yaw: 0}
  - {center: [1.125, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.125, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 8.85], size: [0.75, 0.3], yaw: 0}
  - {center: [4.725, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 9.075], size: [0.6, 0.15], yaw: 0}
  - {center: [3.375, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.65, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.562247367, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
