format: formation-bench-map/1
name: clutter-00237
bounds: {min: [0, 0], max: [4.8, 10.8]}
obstacles:
  - {center: [3.675, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.75, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 3.525], size: [0.15, 1.95], yaw: 0}
  - {center: [2.925, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 3.225], size: [0.15, 1.05], yaw: 0}
  - {center: [3.975, 3.6], size: [0.15, 1.8], yaw: 0}
  - {center: [4.125, 3.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 4.95], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 5.55], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 5.85], size: [0.6, 0.6], yaw: 0}
  - {center: [0.075, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [1.5, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [4.05, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [0.3, 7.5], size: [0.3, 0.3], yaw: 0}
  - {center: [2.1, 7.725], size: [0.3, 0.75], yaw: 0}
  - {center: [4.275, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.325], size: [0.15, 1.05], yaw: 0}
  - {center: [3.375, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 8.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.425, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 9.375], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [1.575, 9.525], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [2.486590339, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
