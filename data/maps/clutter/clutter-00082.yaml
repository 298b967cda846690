format: formation-bench-map/1
name: clutter-00082
bounds: {min: [0, 0], max: [5.25, 10.8]}
obstacles:
  - {center: [4.65, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [4.425, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.05, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [4.875, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [3.9, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 3.825], size: [0.45, 0.45], yaw: 0}
  - {center: [1.65, 3.825], size: [0.6, 0.15], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 4.875], size: [0.45, 0.15], yaw: 0}
  - {center: [3.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 6], size: [0.45, 0.6], yaw: 0}
  - {center: [1.125, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.65, 6.375], size: [0.3, 0.75], yaw: 0}
  - {center: [2.025, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.425], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [5.1, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [4.875, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.5, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 9], size: [0.45, 0.3], yaw: 0}
  - {center: [4.875, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.375], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [3.282076796, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
