format: formation-bench-map/1
name: clutter-00169
bounds: {min: [0, 0], max: [4.5, 11.4]}
obstacles:
  - {center: [3.525, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.45], size: [0.3, 0.9], yaw: 0}
  - {center: [0.675, 6.3], size: [1.05, 0.3], yaw: 0}
  - {center: [1.575, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 6.525], size: [0.45, 0.15], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 6.6], size: [0.6, 0.3], yaw: 0}
  - {center: [0.3, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [0.975, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 10.125], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [1.080558438, 10.8], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
