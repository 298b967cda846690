format: formation-bench-map/1
name: clutter-00063
bounds: {min: [0, 0], max: [4.65, 11.85]}
obstacles:
  - {center: [2.25, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 2.325], size: [0.45, 0.45], yaw: 0}
  - {center: [1.125, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.6, 2.7], size: [0.6, 0.3], yaw: 0}
  - {center: [1.275, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 5.325], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.45], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 7.275], size: [0.45, 0.45], yaw: 0}
  - {center: [3.825, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.625], size: [0.45, 0.15], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 10.575], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.112401827, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
