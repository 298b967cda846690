format: formation-bench-map/1
name: clutter-00032
bounds: {min: [0, 0], max: [4.5, 11.85]}
obstacles:
  - {center: [0.45, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [1.35, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 2.175], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 2.25], size: [0.45, 0.3], yaw: 0}
  - {center: [2.625, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 2.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.2, 2.625], size: [0.3, 0.75], yaw: 0}
  - {center: [2.775, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.975, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 3.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.7, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [2.925, 4.125], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 4.35], size: [0.45, 0.3], yaw: 0}
  - {center: [1.05, 4.65], size: [0.6, 0.3], yaw: 0}
  - {center: [0.675, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 4.875], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [3.525, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 5.4], size: [0.45, 0.6], yaw: 0}
  - {center: [1.575, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.05, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 6.675], size: [0.3, 0.75], yaw: 0}
  - {center: [0.975, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 6.825], size: [0.3, 0.45], yaw: 0}
  - {center: [3.975, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.45, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [1.95, 6.975], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 7.575], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 8.4], size: [0.45, 0.6], yaw: 0}
  - {center: [3.375, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 9.075], size: [0.45, 0.15], yaw: 0}
  - {center: [0.825, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 10.425], size: [0.9, 0.45], yaw: 0}
  - {center: [0.825, 10.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 10.575], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [3.102449817, 11.25], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
