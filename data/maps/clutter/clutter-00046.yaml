format: formation-bench-map/1
name: clutter-00046
bounds: {min: [0, 0], max: [5.1, 11.55]}
obstacles:
  - {center: [4.5, 2.25], size: [0.3, 0.6], yaw: 0}
  - {center: [0.45, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.225], size: [0.45, 1.05], yaw: 0}
  - {center: [2.625, 3.375], size: [0.15, 1.05], yaw: 0}
  - {center: [2.775, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.5, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [4.2, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [4.725, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 4.875], size: [0.15, 1.05], yaw: 0}
  - {center: [3.825, 5.025], size: [0.15, 1.05], yaw: 0}
  - {center: [0.9, 4.95], size: [0.9, 0.3], yaw: 0}
  - {center: [0.375, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 5.175], size: [0.6, 0.15], yaw: 0}
  - {center: [2.775, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 6.525], size: [0.3, 1.05], yaw: 0}
  - {center: [2.625, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 6.45], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 6.675], size: [0.15, 1.05], yaw: 0}
  - {center: [2.85, 6.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.9, 6.75], size: [0.3, 0.6], yaw: 0}
  - {center: [0.525, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.05, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 8.85], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 8.85], size: [0.45, 0.3], yaw: 0}
  - {center: [2.325, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 9.15], size: [0.6, 0.3], yaw: 0}
  - {center: [4.8, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9.9], size: [0.3, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.09, 10], bonus: 10}
goal: {position: [2.336473851, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
