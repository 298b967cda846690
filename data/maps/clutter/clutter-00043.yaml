format: formation-bench-map/1
name: clutter-00043
bounds: {min: [0, 0], max: [4.95, 10.65]}
obstacles:
  - {center: [2.85, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [4.05, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [1.425, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 6.9], size: [0.3, 1.2], yaw: 0}
  - {center: [1.425, 6.975], size: [0.15, 1.05], yaw: 0}
  - {center: [1.575, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [4.575, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [2.289092327, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
