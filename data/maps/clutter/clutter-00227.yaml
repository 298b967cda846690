format: formation-bench-map/1
name: clutter-00227
bounds: {min: [0, 0], max: [4.5, 10.5]}
obstacles:
  - {center: [3.225, 3.075], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.15, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [3.75, 4.5], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.3], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 6.375], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.349094912, 9.9], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
