format: formation-bench-map/1
name: clutter-00170
bounds: {min: [0, 0], max: [5.55, 10.95]}
obstacles:
  - {center: [0.375, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.8, 2.4], size: [0.6, 0.9], yaw: 0}
  - {center: [0.675, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 2.7], size: [0.45, 0.3], yaw: 0}
  - {center: [5.325, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.175, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 3.825], size: [0.45, 0.45], yaw: 0}
  - {center: [2.925, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 4.125], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 4.5], size: [0.6, 0.6], yaw: 0}
  - {center: [0.075, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 4.95], size: [0.45, 0.3], yaw: 0}
  - {center: [1.125, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.25], size: [0.45, 0.3], yaw: 0}
  - {center: [0.9, 5.625], size: [0.3, 0.75], yaw: 0}
  - {center: [0.6, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.95, 5.925], size: [0.6, 0.75], yaw: 0}
  - {center: [3.975, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 6.3], size: [0.15, 1.2], yaw: 0}
  - {center: [3.675, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 6.6], size: [0.15, 0.9], yaw: 0}
  - {center: [1.8, 6.375], size: [0.6, 0.15], yaw: 0}
  - {center: [4.425, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [1.35, 6.525], size: [0.9, 0.15], yaw: 0}
  - {center: [1.275, 6.675], size: [0.75, 0.15], yaw: 0}
  - {center: [4.575, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.975], size: [0.45, 0.45], yaw: 0}
  - {center: [1.575, 8.025], size: [0.15, 1.95], yaw: 0}
  - {center: [3.525, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 7.65], size: [0.3, 0.9], yaw: 0}
  - {center: [1.725, 8.025], size: [0.15, 1.65], yaw: 0}
  - {center: [1.875, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 8.25], size: [0.3, 1.2], yaw: 0}
  - {center: [3.975, 8.025], size: [0.45, 0.45], yaw: 0}
  - {center: [1.425, 8.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 8.625], size: [0.45, 0.75], yaw: 0}
  - {center: [4.05, 8.7], size: [0.3, 0.9], yaw: 0}
  - {center: [0.375, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 8.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 9.075], size: [0.75, 0.75], yaw: 0}
  - {center: [4.275, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.525], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 9.675], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [2.329294926, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
