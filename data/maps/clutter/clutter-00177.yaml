format: formation-bench-map/1
name: clutter-00177
bounds: {min: [0, 0], max: [5.25, 11.1]}
obstacles:
  - {center: [1.125, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 3.9], size: [0.15, 1.5], yaw: 0}
  - {center: [4.425, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.05], size: [0.15, 1.5], yaw: 0}
  - {center: [2.475, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 4.125], size: [0.15, 0.75], yaw: 0}
  - {center: [0.75, 4.35], size: [0.3, 0.9], yaw: 0}
  - {center: [3.825, 4.425], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.575], size: [0.15, 0.75], yaw: 0}
  - {center: [1.2, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 5.025], size: [0.15, 1.35], yaw: 0}
  - {center: [3.525, 5.1], size: [0.15, 1.2], yaw: 0}
  - {center: [1.275, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 4.875], size: [0.45, 0.45], yaw: 0}
  - {center: [0.675, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6], size: [0.15, 0.9], yaw: 0}
  - {center: [4.8, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [0.6, 6], size: [0.6, 0.6], yaw: 0}
  - {center: [1.125, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.55, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.45], size: [0.15, 1.2], yaw: 0}
  - {center: [4.725, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 6.675], size: [0.3, 1.35], yaw: 0}
  - {center: [3.75, 6.45], size: [0.6, 0.6], yaw: 0}
  - {center: [3.375, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6.825], size: [0.45, 0.15], yaw: 0}
  - {center: [3.9, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 8.325], size: [0.3, 1.05], yaw: 0}
  - {center: [2.025, 8.475], size: [0.15, 1.05], yaw: 0}
  - {center: [2.55, 8.325], size: [0.3, 0.75], yaw: 0}
  - {center: [2.775, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 8.775], size: [0.3, 0.75], yaw: 0}
  - {center: [1.875, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.49303653, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
