format: formation-bench-map/1
name: clutter-00039
bounds: {min: [0, 0], max: [4.5, 10.95]}
obstacles:
  - {center: [1.95, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [2.025, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 3.3], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 3.375], size: [0.9, 0.45], yaw: 0}
  - {center: [3.075, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.675], size: [0.75, 0.15], yaw: 0}
  - {center: [2.25, 3.825], size: [0.6, 0.15], yaw: 0}
  - {center: [0.9, 4.35], size: [0.3, 0.9], yaw: 0}
  - {center: [2.25, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 4.65], size: [0.3, 1.2], yaw: 0}
  - {center: [1.125, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 4.8], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.325], size: [0.15, 1.05], yaw: 0}
  - {center: [4.05, 5.4], size: [0.3, 1.2], yaw: 0}
  - {center: [3.15, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.125], size: [0.45, 0.45], yaw: 0}
  - {center: [2.25, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [3.9, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [2.775, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 8.1], size: [0.15, 1.5], yaw: 0}
  - {center: [4.275, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 8.1], size: [0.15, 1.2], yaw: 0}
  - {center: [2.175, 8.25], size: [0.15, 1.2], yaw: 0}
  - {center: [3.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 9.45], size: [0.6, 0.6], yaw: 0}
  - {center: [1.725, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.074611344, 10.35], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
