format: formation-bench-map/1
name: clutter-00155
bounds: {min: [0, 0], max: [5.55, 10.95]}
obstacles:
  - {center: [3.15, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [4.2, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 4.5], size: [0.45, 0.3], yaw: 0}
  - {center: [2.25, 5.175], size: [0.3, 1.05], yaw: 0}
  - {center: [2.025, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 5.175], size: [0.3, 0.75], yaw: 0}
  - {center: [2.775, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.975], size: [0.15, 1.05], yaw: 0}
  - {center: [1.725, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 7.05], size: [0.15, 0.9], yaw: 0}
  - {center: [1.575, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [3.15, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.325], size: [0.45, 0.45], yaw: 0}
  - {center: [4.05, 8.475], size: [0.6, 0.45], yaw: 0}
  - {center: [4.95, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 9.675], size: [0.6, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [1.19707088, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
