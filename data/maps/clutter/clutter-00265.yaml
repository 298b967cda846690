format: formation-bench-map/1
name: clutter-00265
bounds: {min: [0, 0], max: [5.55, 11.7]}
obstacles:
  - {center: [2.7, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [4.95, 2.175], size: [0.9, 0.45], yaw: 0}
  - {center: [0.75, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [2.1, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [4.875, 2.475], size: [0.75, 0.15], yaw: 0}
  - {center: [1.35, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [4.575, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 3.75], size: [0.3, 0.9], yaw: 0}
  - {center: [1.425, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 4.275], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [5.25, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [0.6, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.425], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [0.6, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.35, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 9.075], size: [0.45, 0.45], yaw: 0}
  - {center: [5.1, 9], size: [0.6, 0.3], yaw: 0}
  - {center: [3.375, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [0.225, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [5.25, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 10.275], size: [0.3, 0.45], yaw: 0}
  - {center: [4.65, 10.275], size: [0.6, 0.45], yaw: 0}
  - {center: [0.825, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.85, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 10.425], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [2.102803122, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
