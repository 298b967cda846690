format: formation-bench-map/1
name: clutter-00297
bounds: {min: [0, 0], max: [5.1, 10.8]}
obstacles:
  - {center: [0.375, 2.775], size: [0.15, 1.65], yaw: 0}
  - {center: [4.2, 2.175], size: [0.9, 0.45], yaw: 0}
  - {center: [0.225, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 2.925], size: [0.15, 1.65], yaw: 0}
  - {center: [3.9, 2.475], size: [1.2, 0.15], yaw: 0}
  - {center: [0.675, 3.15], size: [0.15, 1.2], yaw: 0}
  - {center: [3.675, 2.625], size: [1.35, 0.15], yaw: 0}
  - {center: [3.675, 2.775], size: [1.05, 0.15], yaw: 0}
  - {center: [0.825, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [3.525, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 3.75], size: [0.3, 0.9], yaw: 0}
  - {center: [1.875, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 3.9], size: [0.15, 0.9], yaw: 0}
  - {center: [1.65, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [2.475, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 3.75], size: [0.45, 0.3], yaw: 0}
  - {center: [1.425, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 5.25], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 5.475], size: [0.3, 0.75], yaw: 0}
  - {center: [3.225, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [2.475, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.725], size: [0.15, 1.05], yaw: 0}
  - {center: [2.625, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 7.725], size: [0.15, 0.75], yaw: 0}
  - {center: [2.85, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 8.025], size: [0.15, 1.05], yaw: 0}
  - {center: [3.225, 8.1], size: [0.15, 0.9], yaw: 0}
  - {center: [1.575, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 8.25], size: [0.45, 0.6], yaw: 0}
  - {center: [3.375, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 9.075], size: [0.3, 1.05], yaw: 0}
  - {center: [3.975, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 9.3], size: [0.3, 0.6], yaw: 0}
  - {center: [0.975, 9.3], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [1.585935141, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
