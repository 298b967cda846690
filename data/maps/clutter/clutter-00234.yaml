format: formation-bench-map/1
name: clutter-00234
bounds: {min: [0, 0], max: [5.4, 10.65]}
obstacles:
  - {center: [1.275, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [0.3, 2.625], size: [0.3, 1.05], yaw: 0}
  - {center: [1.275, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.075, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 2.925], size: [0.15, 1.05], yaw: 0}
  - {center: [3.225, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.075, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [0.9, 4.575], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 4.95], size: [0.3, 1.2], yaw: 0}
  - {center: [0.675, 4.95], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.475], size: [0.15, 1.35], yaw: 0}
  - {center: [4.5, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 5.7], size: [0.15, 0.9], yaw: 0}
  - {center: [2.625, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.85], size: [0.45, 0.3], yaw: 0}
  - {center: [4.125, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [4.65, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [4.2, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 6.975], size: [0.6, 0.15], yaw: 0}
  - {center: [0.225, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 7.275], size: [0.6, 0.45], yaw: 0}
  - {center: [4.575, 7.125], size: [0.45, 0.15], yaw: 0}
  - {center: [1.2, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.85, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 8.25], size: [0.15, 0.9], yaw: 0}
  - {center: [5.175, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [5.325, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 8.775], size: [0.45, 0.75], yaw: 0}
  - {center: [4.125, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [2.025, 8.775], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 8.925], size: [0.45, 0.15], yaw: 0}
  - {center: [4.875, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.375], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
goal: {position: [2.312900746, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
