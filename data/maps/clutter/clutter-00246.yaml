format: formation-bench-map/1
name: clutter-00246
bounds: {min: [0, 0], max: [4.8, 11.85]}
obstacles:
  - {center: [0.3, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [1.35, 2.4], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 2.925], size: [0.6, 0.45], yaw: 0}
  - {center: [4.05, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.15, 3.375], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.55], size: [0.45, 0.3], yaw: 0}
  - {center: [1.5, 5.925], size: [0.6, 0.75], yaw: 0}
  - {center: [1.425, 6.375], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.15], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [4.725, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.8, 9.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.79, 10], bonus: 10}
goal: {position: [3.599692449, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
