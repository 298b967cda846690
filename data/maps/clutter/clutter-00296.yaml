format: formation-bench-map/1
name: clutter-00296
bounds: {min: [0, 0], max: [5.55, 11.85]}
obstacles:
  - {center: [4.8, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [5.025, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 2.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 2.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.875, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [4.05, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 2.925], size: [0.45, 0.75], yaw: 0}
  - {center: [3.825, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [5.1, 3.75], size: [0.3, 1.2], yaw: 0}
  - {center: [4.8, 3.9], size: [0.3, 1.2], yaw: 0}
  - {center: [5.325, 3.75], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [4.575, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.25], size: [0.45, 0.3], yaw: 0}
  - {center: [4.2, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [5.1, 6.675], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 6.675], size: [0.45, 0.45], yaw: 0}
  - {center: [4.875, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [5.325, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 7.8], size: [0.6, 0.3], yaw: 0}
  - {center: [0.975, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 9.6], size: [0.15, 1.2], yaw: 0}
  - {center: [2.925, 9.975], size: [0.15, 1.05], yaw: 0}
  - {center: [1.65, 10.575], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [3.565623559, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
