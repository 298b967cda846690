format: formation-bench-map/1
name: clutter-00061
bounds: {min: [0, 0], max: [4.8, 11.25]}
obstacles:
  - {center: [0.75, 2.175], size: [0.9, 0.45], yaw: 0}
  - {center: [2.7, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [0.225, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 2.775], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 3], size: [0.3, 1.2], yaw: 0}
  - {center: [1.05, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 2.925], size: [0.15, 1.05], yaw: 0}
  - {center: [1.725, 2.7], size: [0.75, 0.3], yaw: 0}
  - {center: [2.625, 3.15], size: [0.15, 1.2], yaw: 0}
  - {center: [0.75, 3.3], size: [0.3, 1.2], yaw: 0}
  - {center: [2.775, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.2, 5.1], size: [0.3, 1.5], yaw: 0}
  - {center: [3.975, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 5.1], size: [0.15, 1.2], yaw: 0}
  - {center: [3.825, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 5.475], size: [0.15, 1.05], yaw: 0}
  - {center: [2.175, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 5.625], size: [0.15, 1.05], yaw: 0}
  - {center: [0.375, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.3, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 6.75], size: [0.75, 0.3], yaw: 0}
  - {center: [3, 6.9], size: [0.3, 0.6], yaw: 0}
  - {center: [3.375, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.075, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 6.975], size: [0.45, 0.15], yaw: 0}
  - {center: [1.2, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 8.325], size: [0.3, 0.75], yaw: 0}
  - {center: [0.825, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 9.825], size: [0.75, 0.45], yaw: 0}
  - {center: [4.275, 9.825], size: [0.45, 0.45], yaw: 0}
  - {center: [3.525, 9.9], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.79, 10], bonus: 10}
goal: {position: [2.201732358, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
