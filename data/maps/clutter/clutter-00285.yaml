format: formation-bench-map/1
name: clutter-00285
bounds: {min: [0, 0], max: [4.8, 10.5]}
obstacles:
  - {center: [0.525, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [0.9, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [0.6, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [2.475, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [0.975, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 4.05], size: [0.15, 0.9], yaw: 0}
  - {center: [1.725, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [1.875, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [1.425, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 4.5], size: [0.45, 0.3], yaw: 0}
  - {center: [2.925, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [0.45, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.7, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [2.55, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 5.325], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [2.325, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.775], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [0.225, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.85, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 9], size: [0.45, 0.3], yaw: 0}
  - {center: [2.925, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [2.434333031, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
