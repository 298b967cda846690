format: formation-bench-map/1
name: clutter-00223
bounds: {min: [0, 0], max: [5.55, 10.95]}
obstacles:
  - {center: [1.425, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.325], size: [0.45, 0.45], yaw: 0}
  - {center: [2.175, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [1.5, 4.2], size: [0.3, 0.9], yaw: 0}
  - {center: [1.275, 4.35], size: [0.15, 0.9], yaw: 0}
  - {center: [1.725, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 4.725], size: [0.6, 0.75], yaw: 0}
  - {center: [0.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 5.25], size: [0.6, 0.3], yaw: 0}
  - {center: [4.05, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.3, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [2.85, 6.45], size: [0.6, 0.3], yaw: 0}
  - {center: [5.325, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.55, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 6.975], size: [0.75, 0.15], yaw: 0}
  - {center: [0.525, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 7.2], size: [0.75, 0.3], yaw: 0}
  - {center: [0.975, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.175], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.3], size: [0.15, 0.9], yaw: 0}
  - {center: [4.125, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 9.375], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 9.45], size: [0.15, 0.6], yaw: 0}
  - {center: [2.1, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [2.706527589, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
