format: formation-bench-map/1
name: clutter-00284
bounds: {min: [0, 0], max: [5.25, 11.7]}
obstacles:
  - {center: [3.975, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.875, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [4.8, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.425, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 2.7], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 4.125], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 4.875], size: [0.3, 1.05], yaw: 0}
  - {center: [3.075, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.025], size: [0.15, 1.05], yaw: 0}
  - {center: [4.875, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 4.95], size: [0.3, 0.6], yaw: 0}
  - {center: [1.125, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.8, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.15], size: [0.45, 0.3], yaw: 0}
  - {center: [3, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.65, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 7.125], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 7.2], size: [0.6, 0.3], yaw: 0}
  - {center: [3.375, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 7.875], size: [0.45, 0.15], yaw: 0}
  - {center: [2.025, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 8.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.1, 8.7], size: [0.3, 0.3], yaw: 0}
  - {center: [2.325, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 9], size: [0.3, 0.3], yaw: 0}
  - {center: [3.975, 9.375], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 9.45], size: [0.3, 0.6], yaw: 0}
  - {center: [3.825, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [4.275, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 9.45], size: [0.3, 0.6], yaw: 0}
  - {center: [0.675, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.875, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 10.35], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 10.275], size: [0.75, 0.15], yaw: 0}
  - {center: [3.075, 10.425], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [2.271298327, 11.1], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
