format: formation-bench-map/1
name: clutter-00260
bounds: {min: [0, 0], max: [5.55, 11.55]}
obstacles:
  - {center: [1.8, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 3.075], size: [0.45, 0.75], yaw: 0}
  - {center: [4.425, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [5.175, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.8, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 4.05], size: [0.75, 0.6], yaw: 0}
  - {center: [2.175, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 4.05], size: [0.6, 0.3], yaw: 0}
  - {center: [3.9, 4.2], size: [0.6, 0.3], yaw: 0}
  - {center: [3.15, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 4.425], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [3.075, 4.8], size: [0.45, 0.6], yaw: 0}
  - {center: [3.675, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.45, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 5.925], size: [0.15, 1.35], yaw: 0}
  - {center: [2.175, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [2.7, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [2.325, 8.475], size: [0.45, 0.15], yaw: 0}
  - {center: [2.4, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.775], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.25, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 10.125], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [3.254792374, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
