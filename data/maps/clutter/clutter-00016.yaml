format: formation-bench-map/1
name: clutter-00016
bounds: {min: [0, 0], max: [5.25, 11.7]}
obstacles:
  - {center: [1.8, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [4.725, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 2.925], size: [0.45, 0.75], yaw: 0}
  - {center: [3.15, 2.85], size: [0.6, 0.6], yaw: 0}
  - {center: [0.225, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 3.45], size: [0.15, 1.5], yaw: 0}
  - {center: [4.35, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [0.075, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.6], size: [0.15, 1.5], yaw: 0}
  - {center: [4.125, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.225], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 4.125], size: [0.15, 0.75], yaw: 0}
  - {center: [4.35, 4.35], size: [0.3, 0.9], yaw: 0}
  - {center: [4.05, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 4.575], size: [0.6, 0.15], yaw: 0}
  - {center: [4.725, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [3.225, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.875], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.05, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [0.75, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 7.5], size: [0.3, 1.2], yaw: 0}
  - {center: [1.65, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 9.075], size: [0.3, 0.75], yaw: 0}
  - {center: [4.125, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 10.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 10.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.95, 10.2], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [3.188129079, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
