format: formation-bench-map/1
name: clutter-00110
bounds: {min: [0, 0], max: [5.7, 11.4]}
obstacles:
  - {center: [3.525, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [4.35, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [1.875, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 5.625], size: [0.45, 0.45], yaw: 0}
  - {center: [4.725, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 6.6], size: [0.45, 0.3], yaw: 0}
  - {center: [0.975, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.2], size: [0.45, 0.3], yaw: 0}
  - {center: [3.675, 7.425], size: [0.75, 0.45], yaw: 0}
  - {center: [4.2, 7.725], size: [0.3, 0.75], yaw: 0}
  - {center: [3.9, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [1.8, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [5.1, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [5.175, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3, 9.675], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 9.675], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [1.263668399, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
