format: formation-bench-map/1
name: clutter-00242
bounds: {min: [0, 0], max: [4.5, 10.65]}
obstacles:
  - {center: [3.375, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.3, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 2.625], size: [0.45, 0.45], yaw: 0}
  - {center: [4.125, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 4.125], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 5.775], size: [0.45, 0.45], yaw: 0}
  - {center: [3.3, 5.85], size: [0.6, 0.3], yaw: 0}
  - {center: [4.125, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 7.5], size: [0.75, 0.3], yaw: 0}
  - {center: [1.575, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 7.725], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 8.325], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 8.475], size: [0.45, 0.45], yaw: 0}
  - {center: [1.425, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.3], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [2.905541516, 10.05], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
