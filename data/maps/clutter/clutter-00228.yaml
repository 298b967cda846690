format: formation-bench-map/1
name: clutter-00228
bounds: {min: [0, 0], max: [4.5, 10.95]}
obstacles:
  - {center: [0.45, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [2.25, 2.175], size: [0.6, 0.45], yaw: 0}
  - {center: [4.05, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [0.675, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [0.75, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [2.325, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [2.475, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [4.275, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 5.7], size: [0.9, 0.6], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 6.15], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 6.075], size: [0.75, 0.15], yaw: 0}
  - {center: [1.275, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 6.225], size: [0.6, 0.15], yaw: 0}
  - {center: [2.025, 6.375], size: [0.45, 0.15], yaw: 0}
  - {center: [1.875, 6.525], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [1.875, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.45], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.109701428, 10.35], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
