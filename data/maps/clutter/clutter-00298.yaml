format: formation-bench-map/1
name: clutter-00298
bounds: {min: [0, 0], max: [4.5, 11.7]}
obstacles:
  - {center: [1.65, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 3], size: [0.15, 1.2], yaw: 0}
  - {center: [3.675, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [3.075, 2.7], size: [1.05, 0.3], yaw: 0}
  - {center: [3.225, 3], size: [0.75, 0.3], yaw: 0}
  - {center: [3.075, 3.225], size: [0.75, 0.15], yaw: 0}
  - {center: [3.075, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [2.925, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 4.575], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 4.875], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [3.6, 4.95], size: [0.3, 0.6], yaw: 0}
  - {center: [1.425, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.7], size: [0.15, 1.2], yaw: 0}
  - {center: [0.375, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 6.3], size: [0.3, 0.3], yaw: 0}
  - {center: [0.9, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 6.975], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 7.125], size: [0.6, 0.15], yaw: 0}
  - {center: [1.05, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 7.275], size: [0.45, 0.15], yaw: 0}
  - {center: [3.15, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 8.475], size: [0.15, 1.65], yaw: 0}
  - {center: [3.6, 8.25], size: [0.6, 0.9], yaw: 0}
  - {center: [1.725, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 9.075], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 8.775], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 9.675], size: [0.15, 1.65], yaw: 0}
  - {center: [0.825, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 9.825], size: [0.15, 1.35], yaw: 0}
  - {center: [1.2, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 9.75], size: [0.15, 0.9], yaw: 0}
  - {center: [1.5, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 9.9], size: [0.15, 0.9], yaw: 0}
  - {center: [0.075, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 10.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 10.425], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 10.425], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [3.307057906, 11.1], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
