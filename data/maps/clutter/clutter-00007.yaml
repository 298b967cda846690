format: formation-bench-map/1
name: clutter-00007
bounds: {min: [0, 0], max: [4.5, 10.5]}
obstacles:
  - {center: [1.5, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [1.35, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [1.2, 2.475], size: [0.6, 0.45], yaw: 0}
  - {center: [1.275, 2.775], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 4.275], size: [0.3, 0.75], yaw: 0}
  - {center: [1.725, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 5.55], size: [0.45, 0.9], yaw: 0}
  - {center: [2.625, 6.075], size: [0.15, 1.65], yaw: 0}
  - {center: [3.225, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [2.85, 6.525], size: [0.3, 1.05], yaw: 0}
  - {center: [3.075, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [4.125, 8.4], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 8.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.432421015, 9.9], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
