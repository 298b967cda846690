format: formation-bench-map/1
name: clutter-00184
bounds: {min: [0, 0], max: [4.65, 11.55]}
obstacles:
  - {center: [0.375, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [0.3, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 4.65], size: [0.45, 0.3], yaw: 0}
  - {center: [1.275, 4.875], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 7.95], size: [0.45, 0.9], yaw: 0}
  - {center: [0.975, 8.175], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 8.25], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.175], size: [0.45, 0.45], yaw: 0}
  - {center: [3.675, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [3.15, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.675], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 10.2], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 10.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [2.33642986, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
