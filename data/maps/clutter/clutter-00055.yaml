format: formation-bench-map/1
name: clutter-00055
bounds: {min: [0, 0], max: [4.8, 11.1]}
obstacles:
  - {center: [4.275, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 3.075], size: [0.6, 0.45], yaw: 0}
  - {center: [0.975, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 3.525], size: [0.45, 0.45], yaw: 0}
  - {center: [1.2, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.3, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.425], size: [0.45, 0.45], yaw: 0}
  - {center: [0.225, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 5.475], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 6.075], size: [0.45, 0.75], yaw: 0}
  - {center: [2.7, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 6.675], size: [0.15, 1.65], yaw: 0}
  - {center: [2.4, 6.225], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.6], size: [0.15, 1.2], yaw: 0}
  - {center: [1.35, 6.375], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 8.25], size: [0.3, 0.3], yaw: 0}
  - {center: [1.2, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 8.7], size: [0.45, 0.6], yaw: 0}
  - {center: [2.175, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 9.6], size: [0.6, 0.6], yaw: 0}
  - {center: [4.125, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [1.440864318, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
