format: formation-bench-map/1
name: clutter-00042
bounds: {min: [0, 0], max: [5.85, 10.5]}
obstacles:
  - {center: [2.175, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 2.25], size: [0.45, 0.6], yaw: 0}
  - {center: [5.4, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [5.325, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [5.25, 2.625], size: [0.3, 0.75], yaw: 0}
  - {center: [0.525, 3.15], size: [0.15, 1.5], yaw: 0}
  - {center: [0.375, 3.15], size: [0.15, 1.2], yaw: 0}
  - {center: [0.675, 3.225], size: [0.15, 1.35], yaw: 0}
  - {center: [3.6, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 3.15], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 3.825], size: [0.45, 0.45], yaw: 0}
  - {center: [1.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 4.05], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [5.475, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [5.325, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [5.625, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 5.025], size: [0.6, 0.45], yaw: 0}
  - {center: [3.825, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 5.4], size: [0.3, 0.9], yaw: 0}
  - {center: [1.125, 5.4], size: [0.45, 0.6], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 5.85], size: [0.15, 1.2], yaw: 0}
  - {center: [1.425, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.05, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6], size: [0.3, 1.2], yaw: 0}
  - {center: [1.575, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.15], size: [0.15, 1.2], yaw: 0}
  - {center: [5.025, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.25, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 6.75], size: [0.75, 0.6], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [5.625, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.95, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [5.475, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 8.325], size: [0.15, 1.05], yaw: 0}
  - {center: [0.825, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 8.025], size: [0.45, 0.45], yaw: 0}
  - {center: [5.325, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 8.1], size: [0.6, 0.3], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 8.325], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 8.625], size: [0.75, 0.45], yaw: 0}
  - {center: [1.425, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 8.925], size: [0.6, 0.45], yaw: 0}
  - {center: [1.05, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.225], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [2.859520487, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
