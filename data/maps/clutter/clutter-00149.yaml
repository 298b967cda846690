format: formation-bench-map/1
name: clutter-00149
bounds: {min: [0, 0], max: [5.85, 10.95]}
obstacles:
  - {center: [5.25, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [5.025, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.3, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [5.325, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 3.975], size: [0.6, 0.45], yaw: 0}
  - {center: [2.775, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 4.125], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 5.25], size: [0.15, 0.9], yaw: 0}
  - {center: [3.6, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 5.4], size: [0.15, 0.9], yaw: 0}
  - {center: [1.425, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.3, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [1.65, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [2.55, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 7.125], size: [0.45, 0.15], yaw: 0}
  - {center: [4.725, 7.425], size: [0.45, 0.45], yaw: 0}
  - {center: [5.55, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.425, 7.875], size: [0.15, 1.05], yaw: 0}
  - {center: [5.025, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.7, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [3.15, 7.875], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 8.1], size: [0.15, 0.9], yaw: 0}
  - {center: [4.65, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.3, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [2.475, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [5.4, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [1.60212356, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
