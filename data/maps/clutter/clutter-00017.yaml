format: formation-bench-map/1
name: clutter-00017
bounds: {min: [0, 0], max: [4.65, 10.95]}
obstacles:
  - {center: [1.725, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [3.375, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [4.05, 2.775], size: [0.3, 1.35], yaw: 0}
  - {center: [3.3, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 3.225], size: [0.15, 1.35], yaw: 0}
  - {center: [2.025, 3.15], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 3.375], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.275], size: [0.75, 0.75], yaw: 0}
  - {center: [3.375, 4.125], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.325], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [3.9, 5.625], size: [0.6, 0.15], yaw: 0}
  - {center: [2.475, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 5.85], size: [0.45, 0.3], yaw: 0}
  - {center: [0.6, 6.15], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.45], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.35], size: [0.45, 0.6], yaw: 0}
  - {center: [3.525, 7.575], size: [0.45, 0.75], yaw: 0}
  - {center: [4.275, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 7.8], size: [0.15, 0.9], yaw: 0}
  - {center: [3.075, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [3.45, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 9.675], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [2.299039015, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
