format: formation-bench-map/1
name: clutter-00028
bounds: {min: [0, 0], max: [5.7, 11.7]}
obstacles:
  - {center: [4.125, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 2.4], size: [0.6, 0.3], yaw: 0}
  - {center: [2.775, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [0.525, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 3.9], size: [0.15, 1.2], yaw: 0}
  - {center: [3.225, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.9], size: [0.15, 0.9], yaw: 0}
  - {center: [5.175, 3.6], size: [0.75, 0.3], yaw: 0}
  - {center: [2.325, 3.75], size: [0.45, 0.3], yaw: 0}
  - {center: [2.025, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 3.825], size: [0.45, 0.15], yaw: 0}
  - {center: [2.4, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.725], size: [0.45, 0.45], yaw: 0}
  - {center: [3.225, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [3.6, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [4.575, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.05], size: [0.45, 0.3], yaw: 0}
  - {center: [1.2, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 8.625], size: [0.3, 0.75], yaw: 0}
  - {center: [0.225, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 9.075], size: [0.45, 0.45], yaw: 0}
  - {center: [5.475, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.625, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [5.475, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 10.425], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [3.908931331, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
