format: formation-bench-map/1
name: clutter-00205
bounds: {min: [0, 0], max: [4.95, 11.25]}
obstacles:
  - {center: [4.5, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 2.7], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 4.95], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 6.075], size: [0.3, 0.45], yaw: 0}
  - {center: [3.75, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 6.15], size: [0.45, 0.3], yaw: 0}
  - {center: [0.9, 6.45], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.7], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 9.375], size: [0.45, 0.45], yaw: 0}
  - {center: [1.125, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [2.059229928, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
