format: formation-bench-map/1
name: clutter-00290
bounds: {min: [0, 0], max: [4.65, 10.8]}
obstacles:
  - {center: [0.45, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.55], size: [0.3, 0.3], yaw: 0}
  - {center: [2.475, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 6.9], size: [0.3, 0.9], yaw: 0}
  - {center: [1.05, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.975], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 7.275], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 7.425], size: [0.45, 0.15], yaw: 0}
  - {center: [1.95, 7.875], size: [0.6, 0.15], yaw: 0}
  - {center: [1.95, 8.7], size: [0.3, 1.5], yaw: 0}
  - {center: [1.725, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9], size: [0.15, 1.2], yaw: 0}
  - {center: [2.175, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9], size: [0.3, 0.9], yaw: 0}
  - {center: [0.675, 9.15], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [3.408740817, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
