format: formation-bench-map/1
name: clutter-00130
bounds: {min: [0, 0], max: [5.4, 11.85]}
obstacles:
  - {center: [0.525, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 2.7], size: [0.75, 0.3], yaw: 0}
  - {center: [2.925, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 3.45], size: [0.3, 0.9], yaw: 0}
  - {center: [2.925, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.725], size: [0.15, 0.75], yaw: 0}
  - {center: [2.7, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [4.725, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 6.225], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [2.775, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 7.95], size: [0.45, 0.3], yaw: 0}
  - {center: [4.05, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [2.1, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 8.625], size: [0.15, 1.05], yaw: 0}
  - {center: [3.675, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.875, 8.625], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 9.375], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 9.825], size: [0.15, 1.05], yaw: 0}
  - {center: [0.45, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.675, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 10.275], size: [0.15, 0.45], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [2.162766363, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
