format: formation-bench-map/1
name: clutter-00076
bounds: {min: [0, 0], max: [4.65, 10.65]}
obstacles:
  - {center: [4.2, 2.775], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [3.975, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 3.075], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 3.225], size: [0.6, 0.15], yaw: 0}
  - {center: [0.9, 3.375], size: [0.6, 0.15], yaw: 0}
  - {center: [0.9, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 5.175], size: [0.45, 0.75], yaw: 0}
  - {center: [4.125, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.85], size: [0.45, 0.3], yaw: 0}
  - {center: [1.425, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [1.46366975, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
