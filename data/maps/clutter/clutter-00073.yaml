format: formation-bench-map/1
name: clutter-00073
bounds: {min: [0, 0], max: [5.25, 11.1]}
obstacles:
  - {center: [0.3, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [3.75, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [1.8, 2.4], size: [0.3, 0.6], yaw: 0}
  - {center: [1.575, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [2.025, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 2.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.65, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 3.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [4.725, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.6, 4.8], size: [0.6, 0.3], yaw: 0}
  - {center: [2.325, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 5.1], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 5.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 5.475], size: [0.15, 1.05], yaw: 0}
  - {center: [0.75, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 5.475], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.35, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 5.925], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 7.8], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.75, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 8.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.875, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 8.475], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.5, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 9.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [2.000203385, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
