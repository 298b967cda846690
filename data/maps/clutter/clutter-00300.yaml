format: formation-bench-map/1
name: clutter-00300
bounds: {min: [0, 0], max: [4.95, 11.55]}
obstacles:
  - {center: [0.45, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.15, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 2.25], size: [0.6, 0.6], yaw: 0}
  - {center: [3.075, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.575, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 3], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 3.3], size: [0.3, 0.6], yaw: 0}
  - {center: [0.6, 3.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 3.45], size: [0.3, 0.3], yaw: 0}
  - {center: [0.675, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 3.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 4.425], size: [0.15, 0.75], yaw: 0}
  - {center: [3.15, 4.275], size: [0.3, 0.45], yaw: 0}
  - {center: [0.225, 4.425], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 4.875], size: [0.15, 1.35], yaw: 0}
  - {center: [1.425, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 5.1], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 5.55], size: [0.6, 0.3], yaw: 0}
  - {center: [2.85, 5.775], size: [0.6, 0.45], yaw: 0}
  - {center: [1.95, 5.775], size: [0.3, 0.15], yaw: 0}
  - {center: [2.475, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 5.85], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 6.075], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.875], size: [0.15, 1.05], yaw: 0}
  - {center: [0.45, 7.65], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 7.95], size: [0.15, 0.9], yaw: 0}
  - {center: [4.65, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [4.875, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 8.175], size: [0.3, 0.45], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.75], yaw: 0}
  - {center: [4.575, 8.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 8.625], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [4.2, 9.6], size: [0.3, 1.2], yaw: 0}
  - {center: [0.225, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 9.75], size: [0.15, 1.2], yaw: 0}
  - {center: [4.425, 9.525], size: [0.15, 0.75], yaw: 0}
  - {center: [0.375, 9.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9.75], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 9.9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3, 10.275], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.94, 10], bonus: 10}
goal: {position: [2.390270382, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
