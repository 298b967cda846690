format: formation-bench-map/1
name: clutter-00097
bounds: {min: [0, 0], max: [4.5, 11.25]}
obstacles:
  - {center: [0.9, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [2.7, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 2.475], size: [0.6, 0.75], yaw: 0}
  - {center: [2.625, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 2.925], size: [0.15, 1.65], yaw: 0}
  - {center: [0.3, 2.7], size: [0.3, 0.9], yaw: 0}
  - {center: [3.225, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 3], size: [0.15, 1.5], yaw: 0}
  - {center: [0.075, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [3.675, 3], size: [0.15, 1.2], yaw: 0}
  - {center: [1.275, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 3.975], size: [0.15, 1.05], yaw: 0}
  - {center: [3.225, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 4.8], size: [0.45, 0.3], yaw: 0}
  - {center: [0.225, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 5.475], size: [0.15, 1.05], yaw: 0}
  - {center: [0.375, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [4.125, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [1.35, 5.625], size: [0.6, 0.45], yaw: 0}
  - {center: [3.675, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 5.925], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.65], size: [0.45, 0.3], yaw: 0}
  - {center: [2.25, 7.875], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [0.45, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 9], size: [0.15, 1.8], yaw: 0}
  - {center: [0.075, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 8.775], size: [0.15, 1.05], yaw: 0}
  - {center: [3.075, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 8.775], size: [0.3, 0.75], yaw: 0}
  - {center: [3.825, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.45], size: [0.15, 1.2], yaw: 0}
  - {center: [0.375, 9.375], size: [0.15, 0.75], yaw: 0}
  - {center: [3.3, 9.3], size: [0.3, 0.6], yaw: 0}
  - {center: [0.225, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 9.825], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 9.975], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.152533907, 10.65], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
