format: formation-bench-map/1
name: clutter-00159
bounds: {min: [0, 0], max: [4.95, 10.95]}
obstacles:
  - {center: [4.35, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [4.125, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 4.2], size: [0.3, 0.3], yaw: 0}
  - {center: [1.875, 4.35], size: [1.05, 0.3], yaw: 0}
  - {center: [1.275, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 4.575], size: [0.9, 0.15], yaw: 0}
  - {center: [4.35, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 4.725], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [3.9, 5.025], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 5.775], size: [0.45, 0.45], yaw: 0}
  - {center: [4.275, 6.15], size: [0.15, 0.9], yaw: 0}
  - {center: [0.675, 6.6], size: [0.15, 1.5], yaw: 0}
  - {center: [3.15, 6.45], size: [0.3, 1.2], yaw: 0}
  - {center: [4.125, 6.375], size: [0.15, 1.05], yaw: 0}
  - {center: [2.25, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 6.6], size: [0.15, 1.2], yaw: 0}
  - {center: [3.375, 6.45], size: [0.15, 0.9], yaw: 0}
  - {center: [4.5, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [2.1, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 6.75], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 6.975], size: [0.15, 1.35], yaw: 0}
  - {center: [2.775, 6.675], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 6.825], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.225, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 8.175], size: [0.15, 3.15], yaw: 0}
  - {center: [0.075, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.325], size: [0.15, 2.85], yaw: 0}
  - {center: [3.075, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 7.875], size: [0.15, 1.35], yaw: 0}
  - {center: [0.825, 8.85], size: [0.15, 1.8], yaw: 0}
  - {center: [0.525, 8.25], size: [0.45, 0.3], yaw: 0}
  - {center: [3.45, 8.475], size: [0.3, 0.75], yaw: 0}
  - {center: [3.225, 8.625], size: [0.15, 0.75], yaw: 0}
  - {center: [3.675, 8.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.6, 8.475], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 8.7], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 9.15], size: [0.15, 1.2], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 9.225], size: [0.15, 1.05], yaw: 0}
  - {center: [1.5, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [1.725, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 9.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 9.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 9.675], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [2.853901898, 10.35], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
