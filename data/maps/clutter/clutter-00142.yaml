format: formation-bench-map/1
name: clutter-00142
bounds: {min: [0, 0], max: [5.1, 10.65]}
obstacles:
  - {center: [0.375, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 3.75], size: [0.15, 1.8], yaw: 0}
  - {center: [4.425, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.2, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 3.525], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 3.975], size: [0.15, 1.35], yaw: 0}
  - {center: [2.175, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.675], size: [0.45, 0.45], yaw: 0}
  - {center: [0.975, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 4.425], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 5.925], size: [0.6, 0.45], yaw: 0}
  - {center: [3.075, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [4.725, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [4.8, 7.35], size: [0.3, 1.2], yaw: 0}
  - {center: [5.025, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 8.1], size: [0.15, 1.5], yaw: 0}
  - {center: [4.575, 7.725], size: [0.15, 0.75], yaw: 0}
  - {center: [3.75, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 8.175], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 8.325], size: [0.15, 1.05], yaw: 0}
  - {center: [0.825, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 8.4], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 8.25], size: [0.6, 0.3], yaw: 0}
  - {center: [2.325, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 8.625], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [3.320698708, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
