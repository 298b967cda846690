format: formation-bench-map/1
name: clutter-00148
bounds: {min: [0, 0], max: [5.7, 10.5]}
obstacles:
  - {center: [0.9, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [4.35, 2.25], size: [1.2, 0.6], yaw: 0}
  - {center: [1.05, 2.475], size: [0.9, 0.75], yaw: 0}
  - {center: [3.6, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 2.775], size: [0.15, 1.05], yaw: 0}
  - {center: [0.525, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [4.725, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.8, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 3], size: [0.45, 0.3], yaw: 0}
  - {center: [4.95, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.35], size: [0.45, 0.6], yaw: 0}
  - {center: [5.475, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 5.175], size: [0.45, 0.75], yaw: 0}
  - {center: [2.775, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.2, 5.775], size: [0.6, 1.05], yaw: 0}
  - {center: [0.75, 5.625], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 6.45], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 6.9], size: [0.3, 0.6], yaw: 0}
  - {center: [2.475, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.85, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 7.425], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 7.575], size: [0.45, 0.45], yaw: 0}
  - {center: [5.025, 8.025], size: [0.45, 1.35], yaw: 0}
  - {center: [0.525, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 7.725], size: [0.6, 0.15], yaw: 0}
  - {center: [3.525, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.875], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 9.15], size: [0.6, 0.3], yaw: 0}
  - {center: [4.575, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [3.026021457, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
