format: formation-bench-map/1
name: clutter-00275
bounds: {min: [0, 0], max: [5.7, 11.4]}
obstacles:
  - {center: [0.6, 2.175], size: [0.9, 0.45], yaw: 0}
  - {center: [2.775, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 2.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 2.85], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 3.375], size: [0.3, 0.45], yaw: 0}
  - {center: [3, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [0.15, 3.6], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 6.225], size: [0.15, 1.05], yaw: 0}
  - {center: [1.8, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 6.375], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.9, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.95, 6.975], size: [0.6, 0.15], yaw: 0}
  - {center: [2.025, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [2.175, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.8, 7.725], size: [0.3, 0.75], yaw: 0}
  - {center: [1.5, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 7.8], size: [0.45, 0.6], yaw: 0}
  - {center: [3.525, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 8.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.375, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 8.625], size: [0.45, 0.45], yaw: 0}
  - {center: [0.525, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.3, 8.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.825, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 9.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 9.6], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 10.125], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [2.141191603, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
