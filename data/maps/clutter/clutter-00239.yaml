format: formation-bench-map/1
name: clutter-00239
bounds: {min: [0, 0], max: [4.8, 10.5]}
obstacles:
  - {center: [1.05, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.7, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.15], size: [0.15, 1.2], yaw: 0}
  - {center: [3.75, 2.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 3.45], size: [0.15, 1.5], yaw: 0}
  - {center: [4.05, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 3], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 3.525], size: [0.15, 1.35], yaw: 0}
  - {center: [3.825, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 3.3], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.75], size: [0.15, 0.9], yaw: 0}
  - {center: [4.05, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 3.825], size: [0.45, 0.15], yaw: 0}
  - {center: [2.55, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 4.8], size: [0.45, 0.9], yaw: 0}
  - {center: [3.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.3, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [2.325, 6], size: [0.45, 0.3], yaw: 0}
  - {center: [0.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6.9], size: [0.6, 0.9], yaw: 0}
  - {center: [1.05, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [1.18735873, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
