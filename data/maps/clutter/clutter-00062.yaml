format: formation-bench-map/1
name: clutter-00062
bounds: {min: [0, 0], max: [4.5, 11.7]}
obstacles:
  - {center: [3.975, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [0.975, 2.325], size: [0.45, 0.45], yaw: 0}
  - {center: [0.675, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [0.9, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.05, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.95, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.05, 5.1], size: [0.3, 0.9], yaw: 0}
  - {center: [3.825, 5.325], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 5.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.375], size: [0.45, 0.75], yaw: 0}
  - {center: [0.375, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 7.575], size: [0.6, 0.15], yaw: 0}
  - {center: [4.125, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [4.05, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 9.225], size: [0.45, 0.45], yaw: 0}
  - {center: [1.575, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 9.75], size: [0.3, 0.6], yaw: 0}
  - {center: [1.8, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [3.221190278, 11.1], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
