format: formation-bench-map/1
name: clutter-00050
bounds: {min: [0, 0], max: [4.95, 10.5]}
obstacles:
  - {center: [4.05, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 3.225], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 4.2], size: [0.15, 0.9], yaw: 0}
  - {center: [3.525, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 4.275], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 4.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 6.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.825, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 6.825], size: [0.15, 1.05], yaw: 0}
  - {center: [2.925, 6.9], size: [0.15, 0.9], yaw: 0}
  - {center: [3.225, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.6, 7.875], size: [0.6, 0.45], yaw: 0}
  - {center: [3.675, 8.175], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 8.925], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [1.29772842, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
