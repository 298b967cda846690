format: formation-bench-map/1
name: clutter-00291
bounds: {min: [0, 0], max: [4.95, 11.4]}
obstacles:
  - {center: [2.55, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [0.45, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [2.55, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [3.825, 2.475], size: [0.45, 0.45], yaw: 0}
  - {center: [2.55, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 2.775], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 2.85], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 5.475], size: [0.3, 0.75], yaw: 0}
  - {center: [1.875, 5.7], size: [0.15, 0.9], yaw: 0}
  - {center: [2.1, 5.7], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 5.925], size: [0.6, 0.45], yaw: 0}
  - {center: [2.325, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 8.85], size: [0.6, 0.3], yaw: 0}
  - {center: [0.9, 9.075], size: [0.9, 0.15], yaw: 0}
  - {center: [0.675, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 9.6], size: [0.15, 0.9], yaw: 0}
  - {center: [1.575, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.8, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.45, 9.6], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 9.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [1.875, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 10.05], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [2.971430596, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
