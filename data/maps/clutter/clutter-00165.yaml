format: formation-bench-map/1
name: clutter-00165
bounds: {min: [0, 0], max: [5.25, 11.55]}
obstacles:
  - {center: [4.5, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [4.35, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [4.275, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [4.125, 2.925], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 3], size: [0.15, 1.2], yaw: 0}
  - {center: [3.825, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 3.075], size: [0.15, 1.05], yaw: 0}
  - {center: [3.525, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.05], size: [0.45, 0.3], yaw: 0}
  - {center: [0.9, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [0.6, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [3.975, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 5.4], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 5.4], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 5.925], size: [0.3, 0.75], yaw: 0}
  - {center: [0.975, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.45], size: [0.45, 0.3], yaw: 0}
  - {center: [1.275, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.2, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 7.575], size: [0.3, 1.05], yaw: 0}
  - {center: [3.525, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 7.65], size: [0.9, 0.3], yaw: 0}
  - {center: [3.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [4.5, 9.6], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 9.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [2.318458785, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
