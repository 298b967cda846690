format: formation-bench-map/1
name: clutter-00233
bounds: {min: [0, 0], max: [4.5, 10.5]}
obstacles:
  - {center: [3.075, 2.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 2.625], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 6.675], size: [0.6, 0.15], yaw: 0}
  - {center: [2.475, 6.825], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [0.75, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [3.9, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.075], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [1.072130102, 9.9], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
