format: formation-bench-map/1
name: clutter-00072
bounds: {min: [0, 0], max: [5.55, 11.4]}
obstacles:
  - {center: [3.15, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [4.35, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [5.175, 2.25], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [4.5, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [5.025, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 2.325], size: [0.75, 0.15], yaw: 0}
  - {center: [4.8, 2.4], size: [0.3, 0.3], yaw: 0}
  - {center: [3.75, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [4.275, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 2.625], size: [0.6, 0.15], yaw: 0}
  - {center: [4.425, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 2.775], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [1.65, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [1.425, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 4.05], size: [0.45, 0.6], yaw: 0}
  - {center: [2.925, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [5.25, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [5.475, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 5.625], size: [0.3, 1.05], yaw: 0}
  - {center: [4.05, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 5.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 5.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [1.725, 6.15], size: [0.45, 0.3], yaw: 0}
  - {center: [5.325, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 6.75], size: [0.3, 0.6], yaw: 0}
  - {center: [3.825, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [5.025, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 8.325], size: [0.3, 0.75], yaw: 0}
  - {center: [4.275, 8.4], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 8.85], size: [0.15, 1.5], yaw: 0}
  - {center: [5.025, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 9], size: [0.15, 1.2], yaw: 0}
  - {center: [4.725, 8.475], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 9], size: [0.15, 0.9], yaw: 0}
  - {center: [0.975, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.85, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.8, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [1.097134819, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
