format: formation-bench-map/1
name: clutter-00224
bounds: {min: [0, 0], max: [4.65, 11.85]}
obstacles:
  - {center: [3.825, 2.25], size: [0.45, 0.6], yaw: 0}
  - {center: [3.525, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.9, 2.625], size: [0.3, 0.15], yaw: 0}
  - {center: [4.425, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 3.225], size: [0.45, 0.45], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.75, 4.575], size: [0.3, 0.75], yaw: 0}
  - {center: [0.375, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [0.975, 4.65], size: [0.15, 0.6], yaw: 0}
  - {center: [0.075, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 5.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 5.625], size: [0.45, 0.15], yaw: 0}
  - {center: [3.525, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 6.45], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 7.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 8.025], size: [0.3, 0.75], yaw: 0}
  - {center: [2.925, 8.1], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.775, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.525, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 8.55], size: [0.3, 0.6], yaw: 0}
  - {center: [3.225, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.6, 8.625], size: [0.3, 0.45], yaw: 0}
  - {center: [4.125, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [4.05, 10.425], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [1.375786003, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
