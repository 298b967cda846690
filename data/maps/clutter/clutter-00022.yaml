format: formation-bench-map/1
name: clutter-00022
bounds: {min: [0, 0], max: [5.25, 11.7]}
obstacles:
  - {center: [1.35, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [2.85, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [2.775, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [2.775, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.125], size: [0.45, 0.75], yaw: 0}
  - {center: [4.275, 4.65], size: [0.15, 1.5], yaw: 0}
  - {center: [4.875, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 4.5], size: [0.15, 0.9], yaw: 0}
  - {center: [0.9, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [4.5, 4.8], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [4.725, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.45, 6.225], size: [0.6, 0.45], yaw: 0}
  - {center: [3.075, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 6.525], size: [0.45, 0.15], yaw: 0}
  - {center: [3.6, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 7.8], size: [0.45, 0.6], yaw: 0}
  - {center: [1.125, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [4.5, 8.4], size: [0.6, 0.3], yaw: 0}
  - {center: [2.025, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 9], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 9.9], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 10.05], size: [0.3, 0.3], yaw: 0}
  - {center: [4.425, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 10.35], size: [0.3, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [3.45816257, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
