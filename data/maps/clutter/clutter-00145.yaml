format: formation-bench-map/1
name: clutter-00145
bounds: {min: [0, 0], max: [5.55, 10.65]}
obstacles:
  - {center: [1.35, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 2.55], size: [0.45, 0.9], yaw: 0}
  - {center: [0.675, 2.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.5, 3], size: [0.3, 1.5], yaw: 0}
  - {center: [0.525, 2.925], size: [0.15, 1.05], yaw: 0}
  - {center: [1.275, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 2.55], size: [0.45, 0.3], yaw: 0}
  - {center: [4.725, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 3.075], size: [0.15, 1.05], yaw: 0}
  - {center: [4.875, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [4.2, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [5.1, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.075, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 3.375], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [2.175, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 3.6], size: [0.45, 0.3], yaw: 0}
  - {center: [4.425, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 4.125], size: [0.45, 0.15], yaw: 0}
  - {center: [4.65, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 4.8], size: [0.3, 0.9], yaw: 0}
  - {center: [3.225, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 5.4], size: [0.15, 0.9], yaw: 0}
  - {center: [2.625, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 5.7], size: [0.45, 0.3], yaw: 0}
  - {center: [2.325, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 5.775], size: [0.6, 0.15], yaw: 0}
  - {center: [0.45, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 5.925], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [3.3, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 7.425], size: [0.45, 0.45], yaw: 0}
  - {center: [2.475, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 8.1], size: [0.3, 1.5], yaw: 0}
  - {center: [4.425, 8.025], size: [0.15, 1.35], yaw: 0}
  - {center: [2.775, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [4.2, 8.1], size: [0.3, 1.2], yaw: 0}
  - {center: [4.575, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 8.7], size: [0.15, 1.5], yaw: 0}
  - {center: [3.075, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 8.55], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 8.85], size: [0.15, 1.2], yaw: 0}
  - {center: [2.775, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 8.85], size: [0.3, 1.2], yaw: 0}
  - {center: [0.45, 8.775], size: [0.3, 0.75], yaw: 0}
  - {center: [0.225, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 8.925], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [2.51905909, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
