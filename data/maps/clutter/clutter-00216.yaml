format: formation-bench-map/1
name: clutter-00216
bounds: {min: [0, 0], max: [5.55, 11.4]}
obstacles:
  - {center: [4.575, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [4.125, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [1.5, 3.075], size: [0.3, 1.05], yaw: 0}
  - {center: [4.05, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.725, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 3.9], size: [0.15, 1.2], yaw: 0}
  - {center: [0.45, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 3.975], size: [0.15, 1.05], yaw: 0}
  - {center: [0.225, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 3.75], size: [0.45, 0.3], yaw: 0}
  - {center: [1.425, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 5.85], size: [0.3, 0.9], yaw: 0}
  - {center: [3.075, 6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.85, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 5.925], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [5.175, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [5.025, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [5.325, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 7.8], size: [0.45, 0.6], yaw: 0}
  - {center: [4.125, 8.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.05, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 9.9], size: [0.3, 0.6], yaw: 0}
  - {center: [0.375, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 9.975], size: [0.15, 0.45], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [3.54657514, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
