format: formation-bench-map/1
name: clutter-00283
bounds: {min: [0, 0], max: [4.65, 11.25]}
obstacles:
  - {center: [4.2, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 2.55], size: [0.6, 0.3], yaw: 0}
  - {center: [1.875, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 2.775], size: [0.45, 0.15], yaw: 0}
  - {center: [4.275, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 3.3], size: [0.45, 0.3], yaw: 0}
  - {center: [4.125, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.8], size: [0.45, 0.6], yaw: 0}
  - {center: [0.075, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 4.95], size: [0.45, 0.6], yaw: 0}
  - {center: [3.825, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 8.1], size: [0.6, 0.3], yaw: 0}
  - {center: [3.75, 8.55], size: [0.6, 0.9], yaw: 0}
  - {center: [3.375, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.55], size: [0.45, 0.6], yaw: 0}
  - {center: [3.075, 9.45], size: [0.15, 1.2], yaw: 0}
  - {center: [4.2, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 9.3], size: [0.45, 0.6], yaw: 0}
  - {center: [0.525, 9.6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.925, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [3.3, 9.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.5, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.2, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [2.335965475, 10.65], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
