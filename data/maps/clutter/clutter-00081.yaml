format: formation-bench-map/1
name: clutter-00081
bounds: {min: [0, 0], max: [4.95, 10.65]}
obstacles:
  - {center: [0.975, 2.25], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [4.575, 2.1], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 2.625], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 3.375], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [1.35, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 4.05], size: [0.3, 0.6], yaw: 0}
  - {center: [4.35, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 5.1], size: [0.3, 0.6], yaw: 0}
  - {center: [1.575, 5.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 5.475], size: [0.15, 1.05], yaw: 0}
  - {center: [0.975, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.05, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 5.85], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 7.725], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.65], size: [0.45, 0.3], yaw: 0}
  - {center: [0.75, 7.875], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 7.8], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.625, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 9], size: [0.3, 0.9], yaw: 0}
  - {center: [3.975, 8.625], size: [0.75, 0.15], yaw: 0}
  - {center: [0.6, 8.85], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 8.85], size: [0.6, 0.3], yaw: 0}
  - {center: [0.525, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 9.225], size: [0.45, 0.45], yaw: 0}
  - {center: [0.075, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 9.375], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [2.928944953, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
