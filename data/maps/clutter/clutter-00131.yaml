format: formation-bench-map/1
name: clutter-00131
bounds: {min: [0, 0], max: [5.55, 11.4]}
obstacles:
  - {center: [0.375, 2.25], size: [0.45, 0.6], yaw: 0}
  - {center: [0.675, 3.075], size: [0.15, 1.95], yaw: 0}
  - {center: [0.825, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [5.1, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 3.675], size: [0.6, 1.35], yaw: 0}
  - {center: [5.175, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 4.125], size: [0.15, 1.65], yaw: 0}
  - {center: [1.575, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 4.2], size: [0.45, 0.6], yaw: 0}
  - {center: [1.125, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [4.05, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 5.025], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [0.9, 6.6], size: [0.3, 1.8], yaw: 0}
  - {center: [0.675, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 6.375], size: [0.3, 1.05], yaw: 0}
  - {center: [0.525, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6.3], size: [0.75, 0.6], yaw: 0}
  - {center: [1.125, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.65, 7.125], size: [0.6, 0.45], yaw: 0}
  - {center: [2.175, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.725], size: [0.15, 1.05], yaw: 0}
  - {center: [4.95, 7.575], size: [0.6, 0.75], yaw: 0}
  - {center: [1.8, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 8.325], size: [0.15, 1.65], yaw: 0}
  - {center: [0.825, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.45, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 1.05], yaw: 0}
  - {center: [0.825, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.175], size: [0.45, 0.45], yaw: 0}
  - {center: [3.075, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 8.025], size: [0.45, 0.15], yaw: 0}
  - {center: [0.225, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.05, 9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.15, 10.05], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 10.05], size: [0.3, 0.3], yaw: 0}
  - {center: [3.45, 10.125], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [1.502154584, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
