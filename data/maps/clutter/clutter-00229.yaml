format: formation-bench-map/1
name: clutter-00229
bounds: {min: [0, 0], max: [4.8, 11.25]}
obstacles:
  - {center: [1.725, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 4.275], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 4.575], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 5.25], size: [0.45, 0.3], yaw: 0}
  - {center: [2.85, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [2.7, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 9.525], size: [0.3, 0.75], yaw: 0}
  - {center: [1.125, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 9.675], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.79, 10], bonus: 10}
goal: {position: [2.337813635, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
