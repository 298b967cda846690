format: formation-bench-map/1
name: clutter-00202
bounds: {min: [0, 0], max: [4.65, 10.8]}
obstacles:
  - {center: [1.425, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 4.125], size: [0.15, 1.05], yaw: 0}
  - {center: [2.925, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 4.2], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [4.2, 5.025], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 5.175], size: [0.45, 0.45], yaw: 0}
  - {center: [2.625, 5.85], size: [0.15, 1.5], yaw: 0}
  - {center: [3.375, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 5.475], size: [0.6, 0.45], yaw: 0}
  - {center: [3.525, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 5.55], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 6.9], size: [0.3, 1.2], yaw: 0}
  - {center: [2.925, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 7.425], size: [0.15, 1.65], yaw: 0}
  - {center: [3.525, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [3.15, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 7.875], size: [0.6, 0.45], yaw: 0}
  - {center: [3.45, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.75, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [3.560695353, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
