format: formation-bench-map/1
name: clutter-00267
bounds: {min: [0, 0], max: [5.7, 11.4]}
obstacles:
  - {center: [3.075, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 2.175], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 2.25], size: [0.15, 0.6], yaw: 0}
  - {center: [5.325, 2.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [5.25, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [5.325, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [4.725, 3.825], size: [0.45, 0.45], yaw: 0}
  - {center: [1.425, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 4.05], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 5.025], size: [0.45, 0.45], yaw: 0}
  - {center: [4.575, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.6, 5.925], size: [0.6, 0.15], yaw: 0}
  - {center: [2.325, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 6.3], size: [0.6, 0.6], yaw: 0}
  - {center: [1.125, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.1, 6.45], size: [0.3, 0.3], yaw: 0}
  - {center: [5.1, 6.525], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 6.675], size: [0.45, 0.45], yaw: 0}
  - {center: [5.325, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 7.425], size: [0.6, 0.15], yaw: 0}
  - {center: [4.125, 7.575], size: [0.45, 0.15], yaw: 0}
  - {center: [3.75, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [5.4, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 9.45], size: [0.45, 0.3], yaw: 0}
  - {center: [2.025, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [5.475, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 10.125], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [3.786277276, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
