format: formation-bench-map/1
name: clutter-00074
bounds: {min: [0, 0], max: [5.7, 10.8]}
obstacles:
  - {center: [0.675, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [1.8, 2.025], size: [0.9, 0.15], yaw: 0}
  - {center: [3.75, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [5.475, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.65, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [3.75, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.525], size: [0.45, 0.45], yaw: 0}
  - {center: [1.5, 3.75], size: [0.3, 0.6], yaw: 0}
  - {center: [2.25, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [4.8, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.975, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 4.5], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 4.65], size: [0.3, 0.6], yaw: 0}
  - {center: [2.475, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 4.725], size: [0.3, 0.45], yaw: 0}
  - {center: [4.95, 5.1], size: [0.3, 0.9], yaw: 0}
  - {center: [5.175, 5.175], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 5.475], size: [0.6, 0.45], yaw: 0}
  - {center: [3.075, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.9, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.1, 6.15], size: [0.3, 0.6], yaw: 0}
  - {center: [3.675, 6.45], size: [0.15, 1.2], yaw: 0}
  - {center: [2.325, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.6, 6.45], size: [0.6, 0.3], yaw: 0}
  - {center: [1.125, 6.6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.85, 6.75], size: [0.3, 0.6], yaw: 0}
  - {center: [3.525, 6.975], size: [0.15, 1.05], yaw: 0}
  - {center: [0.675, 6.675], size: [0.45, 0.15], yaw: 0}
  - {center: [0.75, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 7.875], size: [0.15, 0.75], yaw: 0}
  - {center: [3.225, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [0.75, 7.875], size: [0.6, 0.45], yaw: 0}
  - {center: [1.425, 7.95], size: [0.45, 0.6], yaw: 0}
  - {center: [3.075, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [2.925, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 8.25], size: [0.15, 0.6], yaw: 0}
  - {center: [0.075, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 8.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 8.925], size: [0.6, 0.45], yaw: 0}
  - {center: [0.375, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.95, 9.225], size: [0.3, 0.45], yaw: 0}
  - {center: [0.6, 9.225], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [2.950523289, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
