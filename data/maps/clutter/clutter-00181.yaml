format: formation-bench-map/1
name: clutter-00181
bounds: {min: [0, 0], max: [4.8, 10.5]}
obstacles:
  - {center: [4.275, 2.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 3.375], size: [0.45, 0.15], yaw: 0}
  - {center: [2.025, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.25, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [2.4, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [2.85, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [4.5, 4.35], size: [0.3, 0.6], yaw: 0}
  - {center: [0.375, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 5.1], size: [0.15, 1.8], yaw: 0}
  - {center: [4.275, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 5.025], size: [0.3, 0.45], yaw: 0}
  - {center: [1.65, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 5.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.825, 5.4], size: [0.15, 0.6], yaw: 0}
  - {center: [1.425, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.95, 5.175], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 5.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.375, 5.625], size: [0.15, 0.45], yaw: 0}
  - {center: [2.25, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.4, 5.775], size: [0.3, 0.45], yaw: 0}
  - {center: [2.625, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.75, 6.225], size: [0.9, 0.15], yaw: 0}
  - {center: [2.25, 6.225], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 6.375], size: [0.75, 0.15], yaw: 0}
  - {center: [0.6, 6.525], size: [0.6, 0.15], yaw: 0}
  - {center: [0.45, 6.675], size: [0.6, 0.15], yaw: 0}
  - {center: [0.45, 6.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.5, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 7.275], size: [0.15, 0.75], yaw: 0}
  - {center: [0.975, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [4.35, 7.2], size: [0.3, 0.3], yaw: 0}
  - {center: [2.475, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 8.775], size: [0.45, 0.75], yaw: 0}
  - {center: [2.025, 8.85], size: [0.15, 0.6], yaw: 0}
  - {center: [3.975, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.225, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [0.075, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.25, 9.225], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.79, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.79, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.79, 7.5], bonus: 10}
goal: {position: [3.477888708, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.1, 2.7], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
