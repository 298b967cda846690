format: formation-bench-map/1
name: clutter-00119
bounds: {min: [0, 0], max: [5.25, 10.95]}
obstacles:
  - {center: [0.975, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.475, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.65, 2.1], size: [0.9, 0.3], yaw: 0}
  - {center: [0.9, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 2.7], size: [0.3, 0.9], yaw: 0}
  - {center: [4.5, 2.325], size: [0.9, 0.15], yaw: 0}
  - {center: [1.275, 2.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.35, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [1.125, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 3.975], size: [0.3, 1.05], yaw: 0}
  - {center: [3.675, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 4.125], size: [0.15, 1.05], yaw: 0}
  - {center: [0.225, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 5.55], size: [0.6, 0.3], yaw: 0}
  - {center: [1.8, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 6.375], size: [0.45, 0.45], yaw: 0}
  - {center: [3.675, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 6.675], size: [0.6, 0.45], yaw: 0}
  - {center: [3.45, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 6.975], size: [0.45, 0.15], yaw: 0}
  - {center: [4.275, 7.125], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [4.35, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 9], size: [0.6, 0.3], yaw: 0}
  - {center: [1.875, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.8, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.45, 9.675], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.080584156, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
