format: formation-bench-map/1
name: clutter-00096
bounds: {min: [0, 0], max: [5.1, 10.5]}
obstacles:
  - {center: [3.075, 2.475], size: [0.45, 0.45], yaw: 0}
  - {center: [2.775, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.15, 3.675], size: [0.3, 0.75], yaw: 0}
  - {center: [2.925, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 4.65], size: [0.45, 0.3], yaw: 0}
  - {center: [2.1, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [1.8, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [2.4, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.45], size: [1.35, 0.6], yaw: 0}
  - {center: [0.375, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.05, 6.825], size: [0.6, 0.15], yaw: 0}
  - {center: [1.05, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 8.1], size: [0.6, 0.3], yaw: 0}
  - {center: [0.225, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 8.325], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [2.487396571, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
