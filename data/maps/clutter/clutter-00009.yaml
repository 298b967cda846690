format: formation-bench-map/1
name: clutter-00009
bounds: {min: [0, 0], max: [5.55, 11.7]}
obstacles:
  - {center: [4.575, 2.7], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 3.15], size: [0.15, 1.5], yaw: 0}
  - {center: [4.725, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 2.7], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 5.25], size: [0.9, 0.3], yaw: 0}
  - {center: [0.975, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.325, 6.15], size: [0.45, 0.6], yaw: 0}
  - {center: [5.475, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [4.5, 7.95], size: [0.3, 1.8], yaw: 0}
  - {center: [4.05, 7.275], size: [0.6, 0.15], yaw: 0}
  - {center: [4.875, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 7.425], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 7.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 8.775], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [1.35, 9.675], size: [0.3, 0.75], yaw: 0}
  - {center: [1.65, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [3.730454174, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
