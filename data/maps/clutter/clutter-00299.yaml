format: formation-bench-map/1
name: clutter-00299
bounds: {min: [0, 0], max: [5.55, 11.1]}
obstacles:
  - {center: [1.5, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [3.675, 2.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.8, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [1.5, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [4.725, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [4.575, 2.4], size: [0.45, 0.3], yaw: 0}
  - {center: [4.575, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [1.125, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [5.25, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 3.675], size: [0.45, 0.15], yaw: 0}
  - {center: [4.125, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.9], size: [0.45, 0.3], yaw: 0}
  - {center: [1.725, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 4.5], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 4.875], size: [0.15, 1.05], yaw: 0}
  - {center: [3.075, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 4.95], size: [0.15, 0.9], yaw: 0}
  - {center: [1.725, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.1], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [5.025, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 5.7], size: [0.45, 0.3], yaw: 0}
  - {center: [2.625, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 5.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.775, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 6], size: [0.45, 0.3], yaw: 0}
  - {center: [4.275, 6], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [0.675, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.225], size: [0.6, 0.15], yaw: 0}
  - {center: [0.225, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 6.375], size: [0.75, 0.15], yaw: 0}
  - {center: [1.725, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
goal: {position: [1.002515718, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
