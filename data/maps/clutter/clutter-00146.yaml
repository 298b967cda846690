format: formation-bench-map/1
name: clutter-00146
bounds: {min: [0, 0], max: [4.5, 11.85]}
obstacles:
  - {center: [0.375, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [0.75, 2.25], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 2.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 3.075], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 4.125], size: [0.45, 0.45], yaw: 0}
  - {center: [3.525, 4.2], size: [0.15, 0.3], yaw: 0}
  - {center: [4.125, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.75, 4.425], size: [0.3, 0.15], yaw: 0}
  - {center: [0.6, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 4.95], size: [0.3, 0.3], yaw: 0}
  - {center: [0.525, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 5.625], size: [0.45, 0.45], yaw: 0}
  - {center: [3.525, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 5.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.65, 6.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.05, 7.875], size: [0.3, 0.75], yaw: 0}
  - {center: [0.225, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [4.275, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 8.7], size: [0.15, 0.9], yaw: 0}
  - {center: [0.975, 8.775], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.925], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 10.125], size: [0.6, 0.45], yaw: 0}
  - {center: [3.525, 10.05], size: [0.45, 0.3], yaw: 0}
  - {center: [1.125, 10.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.875, 10.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.45, 10.425], size: [0.3, 0.45], yaw: 0}
  - {center: [1.275, 10.425], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.49, 10], bonus: 10}
goal: {position: [2.640013873, 11.25], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
