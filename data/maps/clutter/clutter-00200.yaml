format: formation-bench-map/1
name: clutter-00200
bounds: {min: [0, 0], max: [4.95, 11.7]}
obstacles:
  - {center: [4.35, 2.4], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.15], size: [0.15, 0.9], yaw: 0}
  - {center: [4.125, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 3.375], size: [0.45, 0.45], yaw: 0}
  - {center: [1.125, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.5], size: [0.45, 0.6], yaw: 0}
  - {center: [0.825, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.65, 4.575], size: [0.6, 0.45], yaw: 0}
  - {center: [2.025, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 6.075], size: [0.45, 0.45], yaw: 0}
  - {center: [4.575, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 7.5], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 7.875], size: [0.15, 1.05], yaw: 0}
  - {center: [0.825, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 8.325], size: [0.6, 0.45], yaw: 0}
  - {center: [2.85, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.6, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 10.425], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [3.26074896, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
