format: formation-bench-map/1
name: clutter-00280
bounds: {min: [0, 0], max: [4.95, 10.65]}
obstacles:
  - {center: [1.5, 2.175], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [1.95, 2.325], size: [0.6, 0.45], yaw: 0}
  - {center: [0.825, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 2.775], size: [0.45, 0.45], yaw: 0}
  - {center: [1.725, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.75, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 4.8], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 5.25], size: [0.15, 1.2], yaw: 0}
  - {center: [1.125, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 6.15], size: [0.45, 0.3], yaw: 0}
  - {center: [3.975, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.2], size: [0.45, 0.6], yaw: 0}
  - {center: [4.125, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [1.8, 8.025], size: [0.3, 1.05], yaw: 0}
  - {center: [4.5, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [2.85, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 8.85], size: [0.6, 0.6], yaw: 0}
  - {center: [4.35, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 9.075], size: [0.3, 0.75], yaw: 0}
  - {center: [4.275, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [2.25, 9.375], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.523736723, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
