format: formation-bench-map/1
name: clutter-00099
bounds: {min: [0, 0], max: [4.95, 10.95]}
obstacles:
  - {center: [0.675, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 2.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 2.625], size: [0.75, 0.15], yaw: 0}
  - {center: [1.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 2.775], size: [0.6, 0.15], yaw: 0}
  - {center: [0.675, 3], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 3.375], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 3.975], size: [0.15, 1.05], yaw: 0}
  - {center: [1.275, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.2], size: [0.15, 0.9], yaw: 0}
  - {center: [2.7, 4.2], size: [0.3, 0.9], yaw: 0}
  - {center: [2.175, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 5.175], size: [0.75, 0.45], yaw: 0}
  - {center: [0.225, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.9, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.15], size: [0.15, 1.2], yaw: 0}
  - {center: [1.425, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9], size: [0.45, 0.6], yaw: 0}
  - {center: [4.575, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 9.3], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [4.725, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.075, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 9.45], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [2.220427642, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
