format: formation-bench-map/1
name: clutter-00252
bounds: {min: [0, 0], max: [5.25, 10.8]}
obstacles:
  - {center: [2.325, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.35, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [4.575, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [2.475, 2.625], size: [0.45, 0.75], yaw: 0}
  - {center: [4.725, 2.325], size: [0.75, 0.15], yaw: 0}
  - {center: [4.8, 2.55], size: [0.6, 0.3], yaw: 0}
  - {center: [2.775, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 2.775], size: [0.6, 0.15], yaw: 0}
  - {center: [0.375, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [2.25, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.7, 3.75], size: [0.6, 0.3], yaw: 0}
  - {center: [4.8, 3.75], size: [0.9, 0.3], yaw: 0}
  - {center: [2.7, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 3.975], size: [0.75, 0.15], yaw: 0}
  - {center: [4.65, 4.35], size: [0.6, 0.6], yaw: 0}
  - {center: [3.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 4.8], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 5.025], size: [0.45, 0.45], yaw: 0}
  - {center: [4.8, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.2, 5.85], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.75, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.175], size: [0.45, 0.45], yaw: 0}
  - {center: [1.575, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 8.625], size: [0.3, 1.05], yaw: 0}
  - {center: [2.625, 8.625], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [0.375, 8.7], size: [0.45, 0.3], yaw: 0}
  - {center: [2.175, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 9.15], size: [0.15, 0.9], yaw: 0}
  - {center: [4.575, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.45, 9.225], size: [0.3, 0.75], yaw: 0}
  - {center: [2.025, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.8, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [5.025, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 9.3], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [3.589093569, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
