format: formation-bench-map/1
name: clutter-00068
bounds: {min: [0, 0], max: [4.65, 11.55]}
obstacles:
  - {center: [0.675, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [0.825, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [0.825, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 6.75], size: [0.3, 0.6], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 7.8], size: [0.45, 0.3], yaw: 0}
  - {center: [3.525, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 8.775], size: [0.15, 0.75], yaw: 0}
  - {center: [3.75, 8.7], size: [0.3, 0.6], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 9], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 9.525], size: [0.15, 1.05], yaw: 0}
  - {center: [2.325, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.675], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 9.75], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.625, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 10.05], size: [0.75, 0.3], yaw: 0}
  - {center: [3, 10.275], size: [0.6, 0.15], yaw: 0}
  - {center: [4.125, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.474215242, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
