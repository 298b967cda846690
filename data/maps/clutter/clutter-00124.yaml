format: formation-bench-map/1
name: clutter-00124
bounds: {min: [0, 0], max: [5.7, 11.7]}
obstacles:
  - {center: [2.925, 2.1], size: [0.75, 0.3], yaw: 0}
  - {center: [2.925, 2.325], size: [0.45, 0.15], yaw: 0}
  - {center: [4.275, 2.7], size: [0.45, 0.3], yaw: 0}
  - {center: [4.425, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [4.5, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [5.475, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [0.975, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [5.475, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.125], size: [0.45, 0.45], yaw: 0}
  - {center: [3.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [5.175, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.3], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 6.675], size: [0.15, 0.75], yaw: 0}
  - {center: [0.6, 6.9], size: [0.3, 0.9], yaw: 0}
  - {center: [4.125, 7.275], size: [0.15, 1.65], yaw: 0}
  - {center: [0.225, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 7.275], size: [0.15, 1.35], yaw: 0}
  - {center: [2.325, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.6, 6.9], size: [0.6, 0.3], yaw: 0}
  - {center: [2.175, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.125], size: [0.45, 0.15], yaw: 0}
  - {center: [3.75, 7.425], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [0.525, 8.1], size: [0.15, 1.5], yaw: 0}
  - {center: [1.5, 7.65], size: [0.3, 0.6], yaw: 0}
  - {center: [0.375, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.325], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.95, 9.375], size: [0.3, 0.75], yaw: 0}
  - {center: [4.725, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [5.175, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 10.275], size: [0.45, 0.45], yaw: 0}
  - {center: [0.9, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 10.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 10.425], size: [0.15, 0.15], yaw: 0}
  - {center: [5.4, 10.425], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [3.749867251, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
