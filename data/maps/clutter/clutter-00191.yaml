format: formation-bench-map/1
name: clutter-00191
bounds: {min: [0, 0], max: [4.5, 10.8]}
obstacles:
  - {center: [1.2, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [3.375, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [4.05, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [3.075, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [2.85, 2.55], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 3.15], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [3.75, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.075, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.425], size: [0.15, 1.05], yaw: 0}
  - {center: [3.975, 4.725], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 4.95], size: [0.15, 1.2], yaw: 0}
  - {center: [2.175, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 5.85], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.6, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 7.05], size: [0.15, 0.9], yaw: 0}
  - {center: [3.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.95], size: [0.45, 0.3], yaw: 0}
  - {center: [0.6, 8.325], size: [0.3, 0.45], yaw: 0}
  - {center: [3.75, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [3.369453451, 10.2], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
