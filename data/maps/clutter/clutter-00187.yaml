format: formation-bench-map/1
name: clutter-00187
bounds: {min: [0, 0], max: [5.7, 11.7]}
obstacles:
  - {center: [1.875, 2.025], size: [0.75, 0.15], yaw: 0}
  - {center: [3.075, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [2.025, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [2.175, 2.325], size: [0.75, 0.15], yaw: 0}
  - {center: [3.15, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 2.475], size: [0.6, 0.45], yaw: 0}
  - {center: [2.4, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [3.3, 2.85], size: [0.3, 0.9], yaw: 0}
  - {center: [3.825, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [3.6, 2.775], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 3.6], size: [0.15, 1.2], yaw: 0}
  - {center: [3.525, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.075, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.55, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 4.875], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 6.45], size: [0.3, 0.6], yaw: 0}
  - {center: [2.175, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [5.1, 7.05], size: [0.6, 0.3], yaw: 0}
  - {center: [5.475, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [5.175, 7.275], size: [0.45, 0.15], yaw: 0}
  - {center: [5.625, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 7.875], size: [0.3, 1.05], yaw: 0}
  - {center: [5.25, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 7.725], size: [0.45, 0.45], yaw: 0}
  - {center: [5.325, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.95], size: [0.75, 0.3], yaw: 0}
  - {center: [3.225, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.225], size: [0.15, 1.05], yaw: 0}
  - {center: [4.125, 9.375], size: [0.15, 1.05], yaw: 0}
  - {center: [5.1, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [3.975, 9.45], size: [0.15, 0.9], yaw: 0}
  - {center: [4.875, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.6, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 10.425], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [1.487621518, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
