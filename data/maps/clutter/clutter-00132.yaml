format: formation-bench-map/1
name: clutter-00132
bounds: {min: [0, 0], max: [5.85, 10.8]}
obstacles:
  - {center: [1.2, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [4.425, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.275, 2.325], size: [0.45, 0.45], yaw: 0}
  - {center: [4.275, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [4.125, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 2.85], size: [0.45, 0.6], yaw: 0}
  - {center: [4.05, 2.925], size: [0.3, 0.75], yaw: 0}
  - {center: [5.475, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [5.325, 3.15], size: [0.15, 0.9], yaw: 0}
  - {center: [5.625, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 3.825], size: [0.15, 1.05], yaw: 0}
  - {center: [5.025, 3.9], size: [0.15, 0.9], yaw: 0}
  - {center: [3.225, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 5.4], size: [0.15, 0.9], yaw: 0}
  - {center: [0.225, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [1.8, 5.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [5.1, 6.3], size: [0.3, 0.6], yaw: 0}
  - {center: [1.875, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 6.6], size: [0.3, 0.9], yaw: 0}
  - {center: [5.325, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 6.675], size: [0.45, 0.45], yaw: 0}
  - {center: [3.675, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [5.025, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 7.2], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 7.425], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [5.4, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [5.175, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [5.625, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 9.525], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [4.110185671, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
