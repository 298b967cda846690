format: formation-bench-map/1
name: clutter-00162
bounds: {min: [0, 0], max: [4.8, 10.8]}
obstacles:
  - {center: [3.3, 2.475], size: [0.3, 1.05], yaw: 0}
  - {center: [3.075, 2.475], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 2.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 2.85], size: [0.15, 0.9], yaw: 0}
  - {center: [3.675, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.1, 3.15], size: [0.3, 0.9], yaw: 0}
  - {center: [2.325, 3.6], size: [0.15, 1.5], yaw: 0}
  - {center: [1.875, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 4.05], size: [0.15, 0.9], yaw: 0}
  - {center: [3.6, 4.125], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 4.5], size: [0.3, 0.9], yaw: 0}
  - {center: [3.825, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 5.55], size: [0.45, 0.6], yaw: 0}
  - {center: [0.225, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 6.3], size: [0.45, 1.2], yaw: 0}
  - {center: [1.425, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 6.375], size: [0.15, 1.05], yaw: 0}
  - {center: [1.65, 6.3], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 8.325], size: [0.45, 0.45], yaw: 0}
  - {center: [0.45, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.575, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [1.2, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [0.9, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [3.760978057, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
