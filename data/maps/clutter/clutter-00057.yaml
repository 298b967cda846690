format: formation-bench-map/1
name: clutter-00057
bounds: {min: [0, 0], max: [5.85, 11.25]}
obstacles:
  - {center: [4.875, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 3.6], size: [0.3, 0.6], yaw: 0}
  - {center: [0.375, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 4.275], size: [0.3, 0.75], yaw: 0}
  - {center: [3.075, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [5.25, 4.35], size: [0.6, 0.3], yaw: 0}
  - {center: [1.425, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [5.625, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [4.725, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.525], size: [0.6, 0.45], yaw: 0}
  - {center: [0.975, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 7.575], size: [0.15, 1.05], yaw: 0}
  - {center: [5.175, 7.35], size: [0.45, 0.6], yaw: 0}
  - {center: [3.825, 7.65], size: [0.15, 0.9], yaw: 0}
  - {center: [4.5, 7.425], size: [0.9, 0.45], yaw: 0}
  - {center: [5.475, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [0.75, 7.725], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [4.95, 7.725], size: [0.6, 0.15], yaw: 0}
  - {center: [4.8, 7.95], size: [0.6, 0.3], yaw: 0}
  - {center: [4.8, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 9.6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.475, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.825], size: [0.45, 0.45], yaw: 0}
  - {center: [2.325, 9.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 9.9], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.84, 10], bonus: 10}
goal: {position: [1.076200874, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
