format: formation-bench-map/1
name: clutter-00089
bounds: {min: [0, 0], max: [4.95, 11.55]}
obstacles:
  - {center: [1.425, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 3], size: [0.3, 0.6], yaw: 0}
  - {center: [1.35, 3.075], size: [0.6, 0.45], yaw: 0}
  - {center: [2.1, 3.15], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 3.225], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 3.45], size: [0.15, 0.9], yaw: 0}
  - {center: [2.925, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 3.525], size: [0.45, 0.15], yaw: 0}
  - {center: [3.225, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 3.9], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 5.55], size: [0.6, 0.6], yaw: 0}
  - {center: [0.375, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 6.6], size: [0.45, 0.3], yaw: 0}
  - {center: [0.75, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 6.75], size: [0.3, 0.3], yaw: 0}
  - {center: [3.15, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.45, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [0.225, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 9.45], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 10.2], size: [0.6, 0.3], yaw: 0}
  - {center: [1.125, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [2.44759785, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
