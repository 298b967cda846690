format: formation-bench-map/1
name: clutter-00198
bounds: {min: [0, 0], max: [5.25, 11.1]}
obstacles:
  - {center: [1.95, 2.025], size: [1.2, 0.15], yaw: 0}
  - {center: [4.65, 2.25], size: [0.6, 0.6], yaw: 0}
  - {center: [0.825, 2.25], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 2.175], size: [1.05, 0.15], yaw: 0}
  - {center: [5.025, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 2.325], size: [0.75, 0.15], yaw: 0}
  - {center: [1.875, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.725, 3], size: [0.45, 0.6], yaw: 0}
  - {center: [1.35, 3], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [1.05, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 3.375], size: [0.15, 0.75], yaw: 0}
  - {center: [3.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 3.3], size: [0.3, 0.6], yaw: 0}
  - {center: [0.975, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 3.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.575, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 3.375], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.875, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 4.275], size: [0.3, 0.75], yaw: 0}
  - {center: [3.825, 5.025], size: [0.15, 1.95], yaw: 0}
  - {center: [3.675, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 4.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 5.7], size: [0.3, 1.5], yaw: 0}
  - {center: [4.275, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.45, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [2.175, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [2.025, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [2.325, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 6.45], size: [0.15, 0.6], yaw: 0}
  - {center: [1.725, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.75, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.2], size: [0.45, 0.9], yaw: 0}
  - {center: [3.075, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [0.375, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.9, 7.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.2, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.975, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9.675], size: [0.15, 0.45], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [1.014634319, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
