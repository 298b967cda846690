format: formation-bench-map/1
name: clutter-00207
bounds: {min: [0, 0], max: [4.65, 11.85]}
obstacles:
  - {center: [3.9, 2.1], size: [1.2, 0.3], yaw: 0}
  - {center: [3.225, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [1.125, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [1.8, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 4.725], size: [0.6, 0.15], yaw: 0}
  - {center: [3.3, 4.875], size: [0.6, 0.15], yaw: 0}
  - {center: [3.45, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.875, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [1.65, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 8.775], size: [0.15, 0.75], yaw: 0}
  - {center: [4.05, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.525], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.05, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.6, 9.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 10.575], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.618167517, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
