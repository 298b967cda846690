format: formation-bench-map/1
name: clutter-00012
bounds: {min: [0, 0], max: [5.1, 10.8]}
obstacles:
  - {center: [0.525, 2.55], size: [0.75, 0.3], yaw: 0}
  - {center: [0.975, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [4.95, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [4.5, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 6.675], size: [0.45, 0.45], yaw: 0}
  - {center: [3.375, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.1, 7.2], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 7.2], size: [0.3, 0.6], yaw: 0}
  - {center: [2.325, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 7.425], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 8.625], size: [0.6, 0.45], yaw: 0}
  - {center: [0.9, 8.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 8.925], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [2.402218303, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
