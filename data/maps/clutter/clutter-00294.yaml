format: formation-bench-map/1
name: clutter-00294
bounds: {min: [0, 0], max: [5.85, 10.5]}
obstacles:
  - {center: [0.45, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [0.45, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 2.925], size: [0.45, 0.15], yaw: 0}
  - {center: [3.3, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [3.6, 4.425], size: [0.3, 0.45], yaw: 0}
  - {center: [3.825, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 4.725], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 4.875], size: [0.9, 0.15], yaw: 0}
  - {center: [0.675, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.575, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [4.875, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [5.175, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.475], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 5.925], size: [0.3, 0.75], yaw: 0}
  - {center: [3.75, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6], size: [0.15, 0.6], yaw: 0}
  - {center: [4.725, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 6.45], size: [0.45, 0.3], yaw: 0}
  - {center: [0.75, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.05, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.825, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 7.425], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 7.875], size: [1.05, 0.15], yaw: 0}
  - {center: [2.625, 8.025], size: [0.75, 0.15], yaw: 0}
  - {center: [0.975, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [3.975, 8.475], size: [0.15, 0.45], yaw: 0}
  - {center: [5.475, 8.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.975, 9.225], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.84, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.84, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.84, 7.5], bonus: 10}
goal: {position: [3.123865996, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.625, 3.225], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
