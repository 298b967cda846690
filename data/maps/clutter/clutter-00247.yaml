format: formation-bench-map/1
name: clutter-00247
bounds: {min: [0, 0], max: [5.25, 10.5]}
obstacles:
  - {center: [2.175, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [2.325, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.55, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [1.8, 2.775], size: [0.3, 0.45], yaw: 0}
  - {center: [2.775, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 2.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.5, 2.925], size: [0.3, 0.45], yaw: 0}
  - {center: [4.275, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.875, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [5.1, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [4.5, 3.675], size: [0.3, 0.45], yaw: 0}
  - {center: [4.725, 3.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.05], size: [0.3, 0.3], yaw: 0}
  - {center: [4.575, 4.2], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.3, 4.8], size: [0.6, 0.3], yaw: 0}
  - {center: [5.025, 4.8], size: [0.45, 0.3], yaw: 0}
  - {center: [3.675, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 5.85], size: [0.3, 0.6], yaw: 0}
  - {center: [0.975, 5.85], size: [0.45, 0.3], yaw: 0}
  - {center: [1.425, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.6, 5.85], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 6.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.05, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.125, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 6.825], size: [0.6, 0.15], yaw: 0}
  - {center: [0.225, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 6.975], size: [0.75, 0.15], yaw: 0}
  - {center: [0.075, 7.2], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 7.35], size: [0.3, 0.6], yaw: 0}
  - {center: [3.075, 7.125], size: [0.45, 0.15], yaw: 0}
  - {center: [3.75, 7.125], size: [0.3, 0.15], yaw: 0}
  - {center: [2.325, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.775, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 7.275], size: [0.45, 0.15], yaw: 0}
  - {center: [4.5, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.8, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 9.075], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 8.925], size: [0.75, 0.15], yaw: 0}
  - {center: [0.525, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.075], size: [0.75, 0.15], yaw: 0}
  - {center: [4.275, 9.225], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
goal: {position: [4.212608945, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
