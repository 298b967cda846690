format: formation-bench-map/1
name: clutter-00225
bounds: {min: [0, 0], max: [4.65, 11.7]}
obstacles:
  - {center: [2.55, 2.4], size: [0.3, 0.9], yaw: 0}
  - {center: [2.325, 2.7], size: [0.15, 1.2], yaw: 0}
  - {center: [2.475, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.95], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6.225], size: [0.15, 2.25], yaw: 0}
  - {center: [1.05, 5.775], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 6.375], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 6.675], size: [0.15, 1.05], yaw: 0}
  - {center: [0.975, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.7, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 9], size: [0.45, 0.3], yaw: 0}
  - {center: [3.525, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [3.3, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.75, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 9.675], size: [0.3, 0.75], yaw: 0}
  - {center: [3.975, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.597136395, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
