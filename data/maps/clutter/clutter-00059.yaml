format: formation-bench-map/1
name: clutter-00059
bounds: {min: [0, 0], max: [5.55, 11.85]}
obstacles:
  - {center: [2.7, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [2.85, 2.25], size: [0.6, 0.3], yaw: 0}
  - {center: [3, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [3.075, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.05, 3.075], size: [0.3, 0.75], yaw: 0}
  - {center: [3.15, 2.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 3.45], size: [0.15, 1.2], yaw: 0}
  - {center: [1.275, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 3.3], size: [0.45, 0.6], yaw: 0}
  - {center: [4.875, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 4.05], size: [0.3, 0.6], yaw: 0}
  - {center: [2.325, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 5.025], size: [0.3, 0.75], yaw: 0}
  - {center: [0.675, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.825, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 6.075], size: [0.3, 0.75], yaw: 0}
  - {center: [4.875, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [2.4, 8.775], size: [0.3, 1.05], yaw: 0}
  - {center: [2.175, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [3.375, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.54, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.54, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.54, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.54, 10], bonus: 10}
goal: {position: [2.986015474, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.475, 3.075], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
