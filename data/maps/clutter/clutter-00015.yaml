format: formation-bench-map/1
name: clutter-00015
bounds: {min: [0, 0], max: [5.7, 11.7]}
obstacles:
  - {center: [0.3, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.05, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.075, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [0.225, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [4.875, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 4.05], size: [0.3, 0.6], yaw: 0}
  - {center: [2.475, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.65, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 4.5], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.9, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 5.4], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 5.625], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 6.075], size: [0.15, 1.05], yaw: 0}
  - {center: [1.275, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [2.325, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [1.425, 6.15], size: [0.45, 0.6], yaw: 0}
  - {center: [3.15, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [5.475, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.25, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 8.625], size: [0.45, 0.45], yaw: 0}
  - {center: [4.575, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 8.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [5.4, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.45, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.85, 9.525], size: [0.3, 0.75], yaw: 0}
  - {center: [0.975, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [2.175, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [5.25, 9.75], size: [0.6, 0.3], yaw: 0}
  - {center: [3.45, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [0.45, 10.2], size: [0.3, 0.6], yaw: 0}
  - {center: [3.75, 10.125], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [1.642769243, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
