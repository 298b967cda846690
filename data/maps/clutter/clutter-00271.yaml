format: formation-bench-map/1
name: clutter-00271
bounds: {min: [0, 0], max: [4.8, 10.8]}
obstacles:
  - {center: [0.375, 2.625], size: [0.15, 1.35], yaw: 0}
  - {center: [2.55, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 3], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 3.525], size: [0.3, 0.75], yaw: 0}
  - {center: [0.675, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 3.6], size: [0.3, 0.6], yaw: 0}
  - {center: [2.775, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 3.975], size: [0.3, 0.15], yaw: 0}
  - {center: [3.3, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 6], size: [0.3, 0.9], yaw: 0}
  - {center: [1.575, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.525], size: [0.45, 1.05], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [1.35, 6.45], size: [0.6, 0.3], yaw: 0}
  - {center: [4.125, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [3.675, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 9.225], size: [0.6, 0.45], yaw: 0}
  - {center: [3.375, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 9.525], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [1.038920747, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
