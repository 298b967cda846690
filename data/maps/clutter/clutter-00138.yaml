format: formation-bench-map/1
name: clutter-00138
bounds: {min: [0, 0], max: [4.95, 10.95]}
obstacles:
  - {center: [2.1, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 5.325], size: [0.15, 1.05], yaw: 0}
  - {center: [1.125, 5.25], size: [0.15, 0.6], yaw: 0}
  - {center: [4.05, 5.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 5.25], size: [0.3, 0.3], yaw: 0}
  - {center: [0.825, 5.625], size: [0.15, 0.75], yaw: 0}
  - {center: [0.675, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [1.125, 7.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.85, 8.55], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 8.55], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 8.925], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.569705239, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
