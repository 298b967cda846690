format: formation-bench-map/1
name: clutter-00196
bounds: {min: [0, 0], max: [4.8, 10.65]}
obstacles:
  - {center: [3.075, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [3.525, 2.7], size: [0.45, 0.3], yaw: 0}
  - {center: [3.15, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 3.225], size: [0.45, 0.45], yaw: 0}
  - {center: [2.55, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.5, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 6.75], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 7.5], size: [0.3, 0.9], yaw: 0}
  - {center: [4.425, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [3.488252096, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
