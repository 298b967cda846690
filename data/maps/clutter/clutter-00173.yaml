format: formation-bench-map/1
name: clutter-00173
bounds: {min: [0, 0], max: [5.85, 10.8]}
obstacles:
  - {center: [5.475, 2.25], size: [0.15, 0.6], yaw: 0}
  - {center: [5.325, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [5.625, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 2.4], size: [0.75, 0.3], yaw: 0}
  - {center: [1.2, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.8, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 3.225], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 3.525], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 4.35], size: [0.6, 0.3], yaw: 0}
  - {center: [4.275, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.575], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [5.475, 5.55], size: [0.45, 0.3], yaw: 0}
  - {center: [3.075, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 6.375], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 6.825], size: [0.15, 1.05], yaw: 0}
  - {center: [0.675, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 6.675], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 7.2], size: [0.3, 0.3], yaw: 0}
  - {center: [1.425, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 8.1], size: [0.45, 0.6], yaw: 0}
  - {center: [1.575, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 9.3], size: [0.3, 0.6], yaw: 0}
  - {center: [0.975, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [2.169094547, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
