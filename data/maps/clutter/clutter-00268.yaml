format: formation-bench-map/1
name: clutter-00268
bounds: {min: [0, 0], max: [4.5, 11.7]}
obstacles:
  - {center: [0.6, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 2.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.225, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.45], size: [0.75, 0.6], yaw: 0}
  - {center: [3.375, 3.9], size: [0.15, 1.2], yaw: 0}
  - {center: [4.275, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.8, 4.05], size: [0.3, 1.2], yaw: 0}
  - {center: [1.575, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.1, 4.35], size: [0.3, 1.5], yaw: 0}
  - {center: [2.7, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [2.4, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 4.275], size: [0.45, 1.05], yaw: 0}
  - {center: [1.425, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.45, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 5.325], size: [0.45, 0.45], yaw: 0}
  - {center: [2.175, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 5.85], size: [0.15, 1.2], yaw: 0}
  - {center: [0.075, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [0.45, 6.075], size: [0.3, 1.05], yaw: 0}
  - {center: [0.675, 6.375], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.85, 6.375], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 6.525], size: [0.45, 0.45], yaw: 0}
  - {center: [0.975, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 6.975], size: [0.15, 1.05], yaw: 0}
  - {center: [3.525, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 7.275], size: [0.45, 0.75], yaw: 0}
  - {center: [2.025, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.65], size: [0.15, 1.2], yaw: 0}
  - {center: [1.725, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [2.7, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.85, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 9.525], size: [0.3, 0.75], yaw: 0}
  - {center: [3.975, 9.675], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 9.9], size: [0.6, 0.3], yaw: 0}
  - {center: [2.625, 10.05], size: [0.45, 0.3], yaw: 0}
  - {center: [4.125, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 10.125], size: [0.45, 0.15], yaw: 0}
  - {center: [2.925, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.15, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 10.425], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [1.736662377, 11.1], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
