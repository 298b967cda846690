format: formation-bench-map/1
name: clutter-00003
bounds: {min: [0, 0], max: [4.8, 11.55]}
obstacles:
  - {center: [3.3, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [3.15, 2.175], size: [0.9, 0.15], yaw: 0}
  - {center: [3.225, 2.325], size: [0.75, 0.15], yaw: 0}
  - {center: [3.15, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 3.675], size: [0.6, 0.45], yaw: 0}
  - {center: [4.125, 3.9], size: [0.45, 0.3], yaw: 0}
  - {center: [0.525, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 4.2], size: [0.45, 0.3], yaw: 0}
  - {center: [4.2, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [4.575, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [4.425, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [4.725, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 7.725], size: [0.9, 0.45], yaw: 0}
  - {center: [3.375, 8.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 9.75], size: [0.45, 0.6], yaw: 0}
  - {center: [1.575, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 9.975], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.79, 10], bonus: 10}
goal: {position: [3.710503728, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
