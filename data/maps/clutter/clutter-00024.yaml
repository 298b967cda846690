format: formation-bench-map/1
name: clutter-00024
bounds: {min: [0, 0], max: [4.65, 10.8]}
obstacles:
  - {center: [2.925, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.325], size: [0.45, 0.45], yaw: 0}
  - {center: [2.025, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.6, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 6], size: [0.45, 0.6], yaw: 0}
  - {center: [2.7, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 9.225], size: [0.3, 0.75], yaw: 0}
  - {center: [1.125, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 9.225], size: [0.15, 0.45], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [3.251701872, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
