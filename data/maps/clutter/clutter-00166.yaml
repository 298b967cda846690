format: formation-bench-map/1
name: clutter-00166
bounds: {min: [0, 0], max: [5.1, 11.7]}
obstacles:
  - {center: [0.3, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.8, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 3.15], size: [0.45, 0.3], yaw: 0}
  - {center: [0.45, 3.9], size: [0.3, 1.5], yaw: 0}
  - {center: [4.725, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 3.675], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 4.875], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 4.8], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 4.875], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [0.6, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [2.175, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.95, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 6.825], size: [0.45, 0.45], yaw: 0}
  - {center: [0.6, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 8.475], size: [0.3, 0.75], yaw: 0}
  - {center: [1.575, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 8.55], size: [0.45, 0.3], yaw: 0}
  - {center: [4.275, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [4.65, 9.3], size: [0.6, 0.3], yaw: 0}
  - {center: [4.275, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.525], size: [0.45, 0.15], yaw: 0}
  - {center: [0.375, 10.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 10.2], size: [0.45, 0.6], yaw: 0}
  - {center: [3.375, 10.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 10.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.09, 10], bonus: 10}
goal: {position: [2.661360877, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
