format: formation-bench-map/1
name: clutter-00214
bounds: {min: [0, 0], max: [5.85, 10.8]}
obstacles:
  - {center: [0.825, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.625, 2.025], size: [1.35, 0.15], yaw: 0}
  - {center: [5.25, 2.4], size: [0.3, 0.9], yaw: 0}
  - {center: [0.975, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [2.925, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [1.05, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 3.15], size: [0.15, 1.5], yaw: 0}
  - {center: [1.125, 3.225], size: [0.45, 0.75], yaw: 0}
  - {center: [4.875, 3.375], size: [0.15, 1.05], yaw: 0}
  - {center: [5.175, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 3.3], size: [0.6, 0.6], yaw: 0}
  - {center: [1.425, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [0.225, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [5.175, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [5.4, 4.05], size: [0.3, 1.2], yaw: 0}
  - {center: [1.2, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.7, 3.825], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [5.625, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.625, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 4.8], size: [0.15, 0.9], yaw: 0}
  - {center: [5.025, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 5.1], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 5.325], size: [0.45, 0.75], yaw: 0}
  - {center: [1.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 5.85], size: [0.15, 1.5], yaw: 0}
  - {center: [2.925, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 6], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [4.95, 7.5], size: [0.3, 0.6], yaw: 0}
  - {center: [0.525, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 8.7], size: [0.15, 1.2], yaw: 0}
  - {center: [2.925, 8.775], size: [0.15, 1.05], yaw: 0}
  - {center: [3.225, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 9.3], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [2.191514968, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
