format: formation-bench-map/1
name: clutter-00056
bounds: {min: [0, 0], max: [5.7, 11.1]}
obstacles:
  - {center: [5.325, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.2, 2.55], size: [0.3, 0.9], yaw: 0}
  - {center: [0.975, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [1.5, 2.55], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.55, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 3.225], size: [0.3, 0.75], yaw: 0}
  - {center: [2.925, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 3.525], size: [0.3, 0.75], yaw: 0}
  - {center: [0.75, 3.6], size: [0.6, 0.6], yaw: 0}
  - {center: [2.475, 3.75], size: [0.15, 0.9], yaw: 0}
  - {center: [0.375, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 3.975], size: [0.3, 1.05], yaw: 0}
  - {center: [3.075, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 5.175], size: [0.45, 1.35], yaw: 0}
  - {center: [4.95, 5.1], size: [0.3, 0.9], yaw: 0}
  - {center: [4.5, 5.175], size: [0.6, 0.75], yaw: 0}
  - {center: [4.05, 5.325], size: [0.3, 0.75], yaw: 0}
  - {center: [3.825, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 6.15], size: [0.15, 1.2], yaw: 0}
  - {center: [0.825, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [5.25, 6.375], size: [0.3, 1.05], yaw: 0}
  - {center: [2.85, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.225], size: [0.45, 0.45], yaw: 0}
  - {center: [4.8, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [5.475, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3.375, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 8.175], size: [0.15, 1.05], yaw: 0}
  - {center: [4.95, 8.25], size: [0.3, 0.9], yaw: 0}
  - {center: [5.325, 8.25], size: [0.15, 0.9], yaw: 0}
  - {center: [2.025, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [5.475, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 9.6], size: [0.3, 0.6], yaw: 0}
  - {center: [5.025, 9.6], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [1.242509651, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
