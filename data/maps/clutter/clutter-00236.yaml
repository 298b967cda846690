format: formation-bench-map/1
name: clutter-00236
bounds: {min: [0, 0], max: [4.5, 11.55]}
obstacles:
  - {center: [4.275, 2.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 2.925], size: [0.15, 1.35], yaw: 0}
  - {center: [0.375, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 3.075], size: [0.15, 1.35], yaw: 0}
  - {center: [2.4, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 3.15], size: [0.15, 1.2], yaw: 0}
  - {center: [2.325, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.75, 4.5], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.025, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 6.3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 9.6], size: [0.3, 0.9], yaw: 0}
  - {center: [3.825, 9.675], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 10.05], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.466718788, 10.95], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
