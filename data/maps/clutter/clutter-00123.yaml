format: formation-bench-map/1
name: clutter-00123
bounds: {min: [0, 0], max: [5.55, 10.5]}
obstacles:
  - {center: [0.525, 2.1], size: [1.05, 0.3], yaw: 0}
  - {center: [0.75, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [5.325, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [5.475, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.8, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 6.9], size: [0.45, 0.3], yaw: 0}
  - {center: [4.125, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [4.05, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 8.55], size: [0.3, 0.6], yaw: 0}
  - {center: [4.575, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.65, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 8.925], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [3.023407628, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
