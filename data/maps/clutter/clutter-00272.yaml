format: formation-bench-map/1
name: clutter-00272
bounds: {min: [0, 0], max: [5.85, 11.4]}
obstacles:
  - {center: [2.775, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 2.325], size: [0.3, 0.75], yaw: 0}
  - {center: [3.975, 2.4], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [5.325, 2.7], size: [0.75, 0.3], yaw: 0}
  - {center: [4.875, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.775, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 3.3], size: [0.15, 0.9], yaw: 0}
  - {center: [5.55, 2.925], size: [0.3, 0.15], yaw: 0}
  - {center: [2.175, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 3.3], size: [0.45, 0.3], yaw: 0}
  - {center: [4.575, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.725, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.7, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [3, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.5, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [0.45, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 6.9], size: [0.3, 0.6], yaw: 0}
  - {center: [0.825, 7.05], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 6.975], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 7.5], size: [0.15, 1.2], yaw: 0}
  - {center: [0.675, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 7.95], size: [0.3, 0.6], yaw: 0}
  - {center: [4.425, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.575, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 8.85], size: [0.45, 0.9], yaw: 0}
  - {center: [2.775, 8.925], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 8.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 9.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3, 9.375], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 10.125], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.84, 10], bonus: 10}
goal: {position: [2.619295152, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
