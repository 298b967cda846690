format: formation-bench-map/1
name: clutter-00112
bounds: {min: [0, 0], max: [5.25, 11.85]}
obstacles:
  - {center: [4.8, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [0.9, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [4.875, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 3.45], size: [0.75, 0.3], yaw: 0}
  - {center: [3.375, 3.825], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 3.825], size: [0.45, 0.45], yaw: 0}
  - {center: [3.6, 3.75], size: [0.3, 0.3], yaw: 0}
  - {center: [2.775, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.675, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 5.175], size: [0.15, 1.35], yaw: 0}
  - {center: [0.075, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 5.175], size: [0.15, 1.05], yaw: 0}
  - {center: [2.325, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.175, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.1], size: [0.15, 0.6], yaw: 0}
  - {center: [3.15, 5.625], size: [0.3, 1.35], yaw: 0}
  - {center: [2.925, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.075, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 6.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 6.3], size: [0.45, 0.3], yaw: 0}
  - {center: [0.675, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 6.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 6.525], size: [0.3, 0.15], yaw: 0}
  - {center: [4.65, 7.35], size: [0.3, 0.3], yaw: 0}
  - {center: [4.5, 8.4], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.725, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.9, 9.375], size: [0.3, 0.75], yaw: 0}
  - {center: [3.675, 9.45], size: [0.15, 0.6], yaw: 0}
  - {center: [4.125, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.05, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [1.8, 10.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.575, 10.5], size: [0.15, 0.3], yaw: 0}
  - {center: [2.025, 10.5], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.24, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.24, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.24, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.24, 10], bonus: 10}
goal: {position: [3.164767226, 11.25], tolerance: 0.3}
start:
  leader: {x: [2.325, 2.925], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
