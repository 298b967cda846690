format: formation-bench-map/1
name: clutter-00163
bounds: {min: [0, 0], max: [4.65, 11.4]}
obstacles:
  - {center: [1.125, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [4.275, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [1.875, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 2.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.15, 3.225], size: [0.3, 0.45], yaw: 0}
  - {center: [1.5, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 4.575], size: [0.6, 0.15], yaw: 0}
  - {center: [3.975, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [1.125, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [2.1, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.65, 6.15], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [4.425, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [0.825, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.3, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.375], size: [0.45, 0.15], yaw: 0}
  - {center: [0.75, 9.825], size: [0.3, 0.75], yaw: 0}
  - {center: [4.425, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.699859093, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
