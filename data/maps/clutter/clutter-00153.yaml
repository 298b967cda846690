format: formation-bench-map/1
name: clutter-00153
bounds: {min: [0, 0], max: [4.5, 11.55]}
obstacles:
  - {center: [0.375, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [2.175, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 2.85], size: [0.6, 0.3], yaw: 0}
  - {center: [4.125, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 3.075], size: [0.6, 0.45], yaw: 0}
  - {center: [0.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [1.05, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 3.9], size: [0.6, 0.3], yaw: 0}
  - {center: [4.275, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [0.375, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6.45], size: [0.15, 1.2], yaw: 0}
  - {center: [4.05, 6.075], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 6.525], size: [0.15, 1.05], yaw: 0}
  - {center: [3.825, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 8.475], size: [0.3, 0.75], yaw: 0}
  - {center: [2.925, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [3.075, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 9.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 9.6], size: [0.3, 0.6], yaw: 0}
  - {center: [0.375, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 9.975], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 10.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.203634492, 10.95], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
