format: formation-bench-map/1
name: clutter-00219
bounds: {min: [0, 0], max: [4.65, 10.5]}
obstacles:
  - {center: [0.45, 2.025], size: [0.6, 0.15], yaw: 0}
  - {center: [3.975, 2.025], size: [0.75, 0.15], yaw: 0}
  - {center: [0.525, 2.175], size: [0.45, 0.15], yaw: 0}
  - {center: [4.05, 2.175], size: [0.6, 0.15], yaw: 0}
  - {center: [0.525, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [3.3, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.525, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 3.075], size: [0.45, 0.45], yaw: 0}
  - {center: [0.75, 4.2], size: [0.3, 2.4], yaw: 0}
  - {center: [0.975, 3.3], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 3.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.45, 3.675], size: [0.3, 0.75], yaw: 0}
  - {center: [0.225, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [4.575, 3.825], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 4.725], size: [0.15, 1.35], yaw: 0}
  - {center: [4.05, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [0.225, 4.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.975, 4.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.075, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 4.725], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 4.575], size: [0.45, 0.15], yaw: 0}
  - {center: [3.825, 4.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 4.8], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 5.175], size: [0.15, 0.45], yaw: 0}
  - {center: [1.35, 5.1], size: [0.3, 0.3], yaw: 0}
  - {center: [1.125, 5.7], size: [0.15, 1.2], yaw: 0}
  - {center: [4.125, 5.25], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 5.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.475], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 5.775], size: [0.45, 0.45], yaw: 0}
  - {center: [0.975, 6.075], size: [0.15, 0.75], yaw: 0}
  - {center: [1.275, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 6.225], size: [0.15, 0.75], yaw: 0}
  - {center: [3.45, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 6.375], size: [0.3, 0.45], yaw: 0}
  - {center: [0.6, 6.6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.375, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.75], size: [0.45, 0.3], yaw: 0}
  - {center: [1.275, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.25, 7.8], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.475, 7.8], size: [0.15, 0.3], yaw: 0}
  - {center: [3.075, 8.175], size: [0.45, 0.15], yaw: 0}
  - {center: [0.3, 8.4], size: [0.3, 0.3], yaw: 0}
  - {center: [3.3, 8.325], size: [0.6, 0.15], yaw: 0}
  - {center: [3.75, 8.475], size: [0.9, 0.15], yaw: 0}
  - {center: [2.1, 8.775], size: [0.3, 0.45], yaw: 0}
  - {center: [3.675, 8.7], size: [0.75, 0.3], yaw: 0}
  - {center: [2.325, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [2.475, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [3.375, 8.925], size: [0.45, 0.15], yaw: 0}
  - {center: [2.175, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [3.225, 9.075], size: [0.45, 0.15], yaw: 0}
  - {center: [4.2, 9.15], size: [0.3, 0.3], yaw: 0}
  - {center: [0.45, 9.225], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 9.225], size: [0.45, 0.15], yaw: 0}
  - {center: [4.425, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
goal: {position: [1.706235447, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
