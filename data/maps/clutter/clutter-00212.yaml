format: formation-bench-map/1
name: clutter-00212
bounds: {min: [0, 0], max: [5.85, 11.1]}
obstacles:
  - {center: [2.025, 2.025], size: [1.35, 0.15], yaw: 0}
  - {center: [3.375, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.95, 2.175], size: [1.2, 0.15], yaw: 0}
  - {center: [3.375, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 2.325], size: [1.05, 0.15], yaw: 0}
  - {center: [2.025, 2.475], size: [0.75, 0.15], yaw: 0}
  - {center: [5.55, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [5.325, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [5.775, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [5.475, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 4.2], size: [0.45, 0.3], yaw: 0}
  - {center: [2.775, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.875, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 6.525], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [2.55, 7.05], size: [0.3, 0.9], yaw: 0}
  - {center: [2.175, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [3, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.55], size: [0.15, 1.8], yaw: 0}
  - {center: [0.225, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 8.25], size: [0.3, 0.9], yaw: 0}
  - {center: [0.825, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.175, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.25, 8.925], size: [0.6, 0.45], yaw: 0}
  - {center: [1.875, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [2.4, 9.375], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [4.391553908, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
