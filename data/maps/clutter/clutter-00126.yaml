format: formation-bench-map/1
name: clutter-00126
bounds: {min: [0, 0], max: [5.7, 11.4]}
obstacles:
  - {center: [1.2, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [1.125, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [1.05, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.05, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 6.45], size: [0.15, 1.5], yaw: 0}
  - {center: [4.125, 6.525], size: [0.15, 1.05], yaw: 0}
  - {center: [4.425, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.75, 6.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.8, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [4.575, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [5.175, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 8.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 9.9], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [1.969323919, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
