format: formation-bench-map/1
name: clutter-00101
bounds: {min: [0, 0], max: [5.1, 11.55]}
obstacles:
  - {center: [1.425, 2.25], size: [0.75, 0.3], yaw: 0}
  - {center: [2.4, 2.325], size: [0.3, 0.45], yaw: 0}
  - {center: [2.025, 2.475], size: [0.45, 0.45], yaw: 0}
  - {center: [2.625, 3.375], size: [0.15, 2.25], yaw: 0}
  - {center: [1.65, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 3.45], size: [0.15, 2.1], yaw: 0}
  - {center: [1.725, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 2.925], size: [0.15, 0.75], yaw: 0}
  - {center: [1.875, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [2.475, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [4.65, 3.375], size: [0.3, 0.75], yaw: 0}
  - {center: [4.425, 3.525], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 3.525], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 3.975], size: [0.15, 1.05], yaw: 0}
  - {center: [4.05, 3.9], size: [0.3, 0.9], yaw: 0}
  - {center: [0.375, 4.2], size: [0.15, 0.9], yaw: 0}
  - {center: [0.525, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [4.65, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [4.575, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.475], size: [0.15, 1.05], yaw: 0}
  - {center: [1.725, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [1.875, 5.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.425, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [4.425, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.6, 6.825], size: [0.3, 0.75], yaw: 0}
  - {center: [3.075, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [2.7, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [4.425, 7.5], size: [0.45, 0.3], yaw: 0}
  - {center: [4.875, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.8], size: [0.15, 0.6], yaw: 0}
  - {center: [1.65, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 7.725], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.4, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.25, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 10.05], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [5.025, 10.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 10.2], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 10.275], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 10.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.09, 10], bonus: 10}
goal: {position: [2.097429187, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
