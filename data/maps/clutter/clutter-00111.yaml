format: formation-bench-map/1
name: clutter-00111
bounds: {min: [0, 0], max: [5.1, 10.8]}
obstacles:
  - {center: [1.35, 2.625], size: [0.3, 0.75], yaw: 0}
  - {center: [4.65, 2.625], size: [0.3, 0.75], yaw: 0}
  - {center: [3.6, 2.625], size: [0.6, 0.45], yaw: 0}
  - {center: [4.425, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 3.15], size: [0.45, 0.6], yaw: 0}
  - {center: [3.375, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [4.8, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [5.025, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.2, 5.7], size: [0.9, 0.3], yaw: 0}
  - {center: [3.375, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 5.925], size: [0.75, 0.15], yaw: 0}
  - {center: [4.125, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 6.15], size: [0.6, 0.3], yaw: 0}
  - {center: [1.5, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.75], size: [0.45, 0.3], yaw: 0}
  - {center: [3.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 7.8], size: [0.6, 0.6], yaw: 0}
  - {center: [2.925, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 8.175], size: [0.15, 1.05], yaw: 0}
  - {center: [3.825, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 8.175], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.45, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 8.475], size: [0.45, 0.45], yaw: 0}
  - {center: [4.725, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [4.2, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 9.525], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [1.955145091, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
