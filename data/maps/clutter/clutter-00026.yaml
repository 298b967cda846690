format: formation-bench-map/1
name: clutter-00026
bounds: {min: [0, 0], max: [5.4, 11.4]}
obstacles:
  - {center: [0.525, 2.025], size: [0.75, 0.15], yaw: 0}
  - {center: [3.525, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [1.35, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.2, 2.4], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.525], size: [0.15, 1.05], yaw: 0}
  - {center: [4.05, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 4.05], size: [0.15, 1.8], yaw: 0}
  - {center: [3.825, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.275], size: [0.15, 1.05], yaw: 0}
  - {center: [2.025, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.575], size: [0.15, 1.05], yaw: 0}
  - {center: [2.475, 4.125], size: [0.75, 0.15], yaw: 0}
  - {center: [4.725, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 4.575], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 4.725], size: [0.15, 1.05], yaw: 0}
  - {center: [2.625, 4.275], size: [0.75, 0.15], yaw: 0}
  - {center: [2.775, 4.425], size: [0.75, 0.15], yaw: 0}
  - {center: [4.275, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [3, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 6.3], size: [0.45, 1.2], yaw: 0}
  - {center: [4.575, 5.925], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 6.225], size: [0.3, 0.75], yaw: 0}
  - {center: [4.875, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 6.6], size: [0.45, 0.6], yaw: 0}
  - {center: [2.175, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 7.275], size: [0.45, 1.35], yaw: 0}
  - {center: [4.125, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 7.425], size: [0.15, 1.35], yaw: 0}
  - {center: [1.575, 7.35], size: [0.15, 1.2], yaw: 0}
  - {center: [1.725, 7.5], size: [0.15, 1.2], yaw: 0}
  - {center: [3.6, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 7.2], size: [0.45, 0.3], yaw: 0}
  - {center: [0.375, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 8.25], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 8.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.875, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 8.475], size: [0.6, 0.45], yaw: 0}
  - {center: [3.675, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 9.225], size: [0.15, 1.05], yaw: 0}
  - {center: [2.1, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [1.875, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 9.375], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 9.375], size: [0.45, 0.45], yaw: 0}
  - {center: [5.025, 9.525], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [0.3, 10.125], size: [0.3, 0.15], yaw: 0}
  - {center: [4.875, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.39, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.39, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.39, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.39, 10], bonus: 10}
goal: {position: [3.668406483, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.4, 3], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
