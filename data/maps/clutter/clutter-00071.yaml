format: formation-bench-map/1
name: clutter-00071
bounds: {min: [0, 0], max: [4.8, 11.1]}
obstacles:
  - {center: [3.375, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 5.1], size: [0.45, 0.3], yaw: 0}
  - {center: [0.975, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 5.55], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 7.575], size: [0.3, 0.75], yaw: 0}
  - {center: [1.125, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 8.175], size: [0.15, 1.65], yaw: 0}
  - {center: [1.875, 8.1], size: [0.15, 1.2], yaw: 0}
  - {center: [1.275, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [2.175, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 8.925], size: [0.45, 0.45], yaw: 0}
  - {center: [1.575, 9.225], size: [0.15, 1.05], yaw: 0}
  - {center: [1.275, 9.375], size: [0.45, 1.05], yaw: 0}
  - {center: [4.35, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 9.75], size: [0.45, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [3.245330598, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
