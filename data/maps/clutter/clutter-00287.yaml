format: formation-bench-map/1
name: clutter-00287
bounds: {min: [0, 0], max: [4.5, 10.95]}
obstacles:
  - {center: [3.225, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.35, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 9.3], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 9.45], size: [0.45, 0.3], yaw: 0}
  - {center: [0.9, 9.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 9.675], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [2.756267317, 10.35], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
