format: formation-bench-map/1
name: clutter-00180
bounds: {min: [0, 0], max: [5.1, 10.65]}
obstacles:
  - {center: [2.175, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 3.15], size: [0.3, 0.6], yaw: 0}
  - {center: [4.575, 3], size: [0.45, 0.3], yaw: 0}
  - {center: [0.225, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.075, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.275], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 4.35], size: [0.15, 1.2], yaw: 0}
  - {center: [4.725, 4.35], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 4.35], size: [0.45, 0.3], yaw: 0}
  - {center: [2.025, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 4.65], size: [0.3, 0.6], yaw: 0}
  - {center: [1.2, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 4.725], size: [0.3, 0.45], yaw: 0}
  - {center: [4.2, 4.725], size: [0.3, 0.45], yaw: 0}
  - {center: [3.375, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 5.025], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.5, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [0.9, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 6.15], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 6.3], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.425], size: [0.15, 1.65], yaw: 0}
  - {center: [3.225, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 6.825], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 7.575], size: [0.15, 1.35], yaw: 0}
  - {center: [4.275, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [0.9, 7.725], size: [0.3, 0.45], yaw: 0}
  - {center: [2.175, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.7], size: [0.15, 1.5], yaw: 0}
  - {center: [3.525, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 8.55], size: [0.15, 0.9], yaw: 0}
  - {center: [2.025, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 8.85], size: [0.15, 1.2], yaw: 0}
  - {center: [2.25, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [2.230433422, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
