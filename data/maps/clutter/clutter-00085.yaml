format: formation-bench-map/1
name: clutter-00085
bounds: {min: [0, 0], max: [5.1, 11.55]}
obstacles:
  - {center: [3.6, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.95, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 3.825], size: [0.3, 0.75], yaw: 0}
  - {center: [0.675, 3.75], size: [0.45, 0.3], yaw: 0}
  - {center: [2.475, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.725], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 6.6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [2.7, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 7.725], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 8.1], size: [0.15, 0.9], yaw: 0}
  - {center: [4.575, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.625], size: [0.15, 1.35], yaw: 0}
  - {center: [1.125, 8.85], size: [0.15, 1.5], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.25, 8.475], size: [0.3, 0.75], yaw: 0}
  - {center: [1.8, 8.475], size: [0.6, 0.45], yaw: 0}
  - {center: [2.475, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.15], size: [0.45, 0.3], yaw: 0}
  - {center: [0.975, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 10.2], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.09, 10], bonus: 10}
goal: {position: [2.932665196, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
