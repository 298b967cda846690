format: formation-bench-map/1
name: clutter-00255
bounds: {min: [0, 0], max: [4.95, 11.1]}
obstacles:
  - {center: [1.125, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.4], size: [1.05, 0.3], yaw: 0}
  - {center: [1.125, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 5.625], size: [0.9, 0.15], yaw: 0}
  - {center: [0.45, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 7.575], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [2.7, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 7.95], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 9.45], size: [0.3, 0.6], yaw: 0}
  - {center: [4.125, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9.45], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [2.155799546, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
