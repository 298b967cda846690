format: formation-bench-map/1
name: clutter-00129
bounds: {min: [0, 0], max: [5.85, 10.65]}
obstacles:
  - {center: [1.875, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.45], size: [0.45, 0.3], yaw: 0}
  - {center: [1.35, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [5.475, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [5.625, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 8.7], size: [0.15, 1.2], yaw: 0}
  - {center: [0.45, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 8.775], size: [0.15, 1.05], yaw: 0}
  - {center: [2.925, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [2.475, 8.775], size: [0.15, 0.75], yaw: 0}
  - {center: [5.625, 8.925], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [3.847794162, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
