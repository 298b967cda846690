format: formation-bench-map/1
name: clutter-00240
bounds: {min: [0, 0], max: [4.5, 11.55]}
obstacles:
  - {center: [3.975, 2.4], size: [0.45, 0.6], yaw: 0}
  - {center: [3.675, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 3.6], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 4.65], size: [0.3, 0.6], yaw: 0}
  - {center: [0.3, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 4.8], size: [0.3, 0.6], yaw: 0}
  - {center: [3.975, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.05], size: [0.15, 0.9], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.2, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9], size: [0.75, 0.6], yaw: 0}
  - {center: [3.225, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 9.225], size: [0.75, 0.45], yaw: 0}
  - {center: [3, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.675, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 9.375], size: [0.6, 0.15], yaw: 0}
  - {center: [1.275, 9.525], size: [0.45, 0.15], yaw: 0}
  - {center: [1.35, 9.675], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [1.846858012, 10.95], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
