format: formation-bench-map/1
name: clutter-00135
bounds: {min: [0, 0], max: [4.65, 11.85]}
obstacles:
  - {center: [1.05, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [1.95, 5.55], size: [0.3, 0.9], yaw: 0}
  - {center: [1.725, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [2.175, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [3.075, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 8.85], size: [0.45, 0.6], yaw: 0}
  - {center: [3.825, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.925], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 9.45], size: [0.15, 1.2], yaw: 0}
  - {center: [3.525, 9.6], size: [0.15, 1.2], yaw: 0}
  - {center: [3.975, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 10.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 10.5], size: [0.45, 0.3], yaw: 0}
  - {center: [1.275, 10.575], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [2.912470207, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
