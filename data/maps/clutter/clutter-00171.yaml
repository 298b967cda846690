format: formation-bench-map/1
name: clutter-00171
bounds: {min: [0, 0], max: [4.95, 10.5]}
obstacles:
  - {center: [2.1, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 2.85], size: [0.75, 0.3], yaw: 0}
  - {center: [4.725, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.225], size: [0.45, 0.45], yaw: 0}
  - {center: [1.275, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.225, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.075, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 4.8], size: [0.45, 0.6], yaw: 0}
  - {center: [4.125, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 5.7], size: [0.45, 0.3], yaw: 0}
  - {center: [4.275, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 6.15], size: [0.3, 0.9], yaw: 0}
  - {center: [0.375, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.6, 6.3], size: [0.6, 0.6], yaw: 0}
  - {center: [0.225, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 6.3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 6.675], size: [0.3, 1.05], yaw: 0}
  - {center: [2.475, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 8.7], size: [0.45, 0.3], yaw: 0}
  - {center: [0.525, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 9.075], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [1.45419161, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
