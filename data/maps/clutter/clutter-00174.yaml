format: formation-bench-map/1
name: clutter-00174
bounds: {min: [0, 0], max: [4.65, 11.4]}
obstacles:
  - {center: [3.675, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 5.025], size: [0.6, 0.45], yaw: 0}
  - {center: [1.2, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 6.6], size: [0.3, 0.6], yaw: 0}
  - {center: [0.225, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 6.75], size: [0.6, 0.3], yaw: 0}
  - {center: [1.425, 6.9], size: [0.45, 0.3], yaw: 0}
  - {center: [2.325, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [1.125, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 7.2], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [2.711709715, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
