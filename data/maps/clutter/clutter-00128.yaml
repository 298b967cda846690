format: formation-bench-map/1
name: clutter-00128
bounds: {min: [0, 0], max: [4.8, 10.8]}
obstacles:
  - {center: [0.975, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 4.05], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.55, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 6.825], size: [0.45, 1.05], yaw: 0}
  - {center: [4.425, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 7.125], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 7.725], size: [0.15, 1.35], yaw: 0}
  - {center: [0.6, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 7.65], size: [0.6, 0.3], yaw: 0}
  - {center: [4.275, 8.25], size: [0.15, 1.5], yaw: 0}
  - {center: [2.925, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 7.875], size: [0.45, 0.15], yaw: 0}
  - {center: [0.075, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.55], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.15, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [4.2, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [2.607804234, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
