format: formation-bench-map/1
name: clutter-00194
bounds: {min: [0, 0], max: [4.95, 11.1]}
obstacles:
  - {center: [0.375, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [1.8, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [3, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 2.85], size: [0.45, 0.3], yaw: 0}
  - {center: [3.825, 3.075], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.9, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 4.05], size: [0.15, 1.5], yaw: 0}
  - {center: [0.675, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 3.975], size: [0.3, 0.75], yaw: 0}
  - {center: [0.225, 4.2], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 3.975], size: [0.75, 0.45], yaw: 0}
  - {center: [0.075, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 4.575], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.55, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.275, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 5.55], size: [0.45, 0.9], yaw: 0}
  - {center: [3.75, 5.55], size: [0.6, 0.6], yaw: 0}
  - {center: [3.225, 5.7], size: [0.45, 0.6], yaw: 0}
  - {center: [2.925, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 6.45], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 7.05], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 8.25], size: [0.75, 1.8], yaw: 0}
  - {center: [2.325, 7.65], size: [0.15, 0.6], yaw: 0}
  - {center: [1.65, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [2.175, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [1.95, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 8.625], size: [0.15, 1.65], yaw: 0}
  - {center: [1.575, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.85], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 9.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 9.45], size: [0.15, 0.9], yaw: 0}
  - {center: [3.825, 9.45], size: [0.15, 0.9], yaw: 0}
  - {center: [0.9, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [2.999296612, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
