format: formation-bench-map/1
name: clutter-00013
bounds: {min: [0, 0], max: [5.55, 10.8]}
obstacles:
  - {center: [0.225, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [0.375, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [4.875, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [0.075, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 6.6], size: [0.3, 0.9], yaw: 0}
  - {center: [3.225, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 7.05], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 7.65], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [5.025, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [5.025, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 8.925], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [2.203132205, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
