format: formation-bench-map/1
name: clutter-00070
bounds: {min: [0, 0], max: [4.5, 11.4]}
obstacles:
  - {center: [1.05, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [1.05, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 3.6], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.875], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 6.225], size: [0.45, 0.15], yaw: 0}
  - {center: [1.875, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.3, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 9.825], size: [0.15, 0.75], yaw: 0}
  - {center: [3.9, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 9.9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 9.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 10.05], size: [0.75, 0.3], yaw: 0}
  - {center: [3.825, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [1.536233151, 10.8], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
