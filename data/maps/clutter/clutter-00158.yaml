format: formation-bench-map/1
name: clutter-00158
bounds: {min: [0, 0], max: [4.8, 10.5]}
obstacles:
  - {center: [0.825, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [1.95, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.075, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [2.55, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 4.575], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.725], size: [0.3, 0.45], yaw: 0}
  - {center: [1.5, 4.875], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.3, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 5.7], size: [0.15, 0.9], yaw: 0}
  - {center: [3.825, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.7, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.55, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 6.9], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [1.275, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.05, 7.2], size: [0.3, 0.6], yaw: 0}
  - {center: [3.75, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.95, 7.875], size: [0.3, 1.05], yaw: 0}
  - {center: [3.825, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [2.325, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 9.225], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [2.080580292, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
