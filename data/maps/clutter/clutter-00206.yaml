format: formation-bench-map/1
name: clutter-00206
bounds: {min: [0, 0], max: [4.65, 11.85]}
obstacles:
  - {center: [1.875, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [1.5, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 2.475], size: [0.6, 0.45], yaw: 0}
  - {center: [1.875, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [2.475, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [0.45, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 4.425], size: [0.45, 0.75], yaw: 0}
  - {center: [1.575, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 4.575], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 4.95], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 5.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.425, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 5.325], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.15, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 7.2], size: [0.45, 0.6], yaw: 0}
  - {center: [3.525, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [2.475, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 9.675], size: [0.3, 0.75], yaw: 0}
  - {center: [4.125, 9.9], size: [0.15, 1.2], yaw: 0}
  - {center: [1.8, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 9.975], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 9.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 10.35], size: [0.45, 0.6], yaw: 0}
  - {center: [4.275, 10.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 10.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 10.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 10.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 10.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 10.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 10.575], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [3.417388278, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
