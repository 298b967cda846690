format: formation-bench-map/1
name: clutter-00140
bounds: {min: [0, 0], max: [4.5, 10.65]}
obstacles:
  - {center: [1.05, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [2.025, 2.25], size: [0.45, 0.6], yaw: 0}
  - {center: [3.9, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 2.4], size: [0.9, 0.3], yaw: 0}
  - {center: [3.525, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.175], size: [0.45, 0.45], yaw: 0}
  - {center: [3.375, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 6.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.45, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [2.7, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.8], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 7.725], size: [0.6, 0.45], yaw: 0}
  - {center: [4.125, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.05, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [0.6, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.351237253, 10.05], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
