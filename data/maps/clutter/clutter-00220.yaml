format: formation-bench-map/1
name: clutter-00220
bounds: {min: [0, 0], max: [4.5, 11.1]}
obstacles:
  - {center: [1.875, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 2.925], size: [0.9, 0.45], yaw: 0}
  - {center: [3.675, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 3.45], size: [0.3, 0.6], yaw: 0}
  - {center: [3.075, 3.225], size: [0.75, 0.15], yaw: 0}
  - {center: [0.675, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 3.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.15, 3.375], size: [0.6, 0.15], yaw: 0}
  - {center: [3.3, 3.525], size: [0.6, 0.15], yaw: 0}
  - {center: [3.45, 3.675], size: [0.6, 0.15], yaw: 0}
  - {center: [1.275, 4.125], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 3.825], size: [0.45, 0.15], yaw: 0}
  - {center: [2.625, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 3.975], size: [0.15, 0.15], yaw: 0}
  - {center: [2.475, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 4.275], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.45, 6.375], size: [0.3, 1.05], yaw: 0}
  - {center: [2.4, 6.45], size: [0.3, 1.2], yaw: 0}
  - {center: [0.225, 6.45], size: [0.15, 0.9], yaw: 0}
  - {center: [0.75, 6.45], size: [0.3, 0.9], yaw: 0}
  - {center: [2.175, 6.45], size: [0.15, 0.9], yaw: 0}
  - {center: [2.625, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 6.6], size: [0.15, 0.9], yaw: 0}
  - {center: [1.95, 6.525], size: [0.3, 0.75], yaw: 0}
  - {center: [4.05, 6.525], size: [0.3, 0.75], yaw: 0}
  - {center: [1.725, 6.6], size: [0.15, 0.6], yaw: 0}
  - {center: [3.825, 6.975], size: [0.15, 1.35], yaw: 0}
  - {center: [1.575, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.275, 6.975], size: [0.45, 0.45], yaw: 0}
  - {center: [0.375, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.5], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [1.8, 8.175], size: [0.3, 0.75], yaw: 0}
  - {center: [1.275, 8.1], size: [0.75, 0.3], yaw: 0}
  - {center: [2.025, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [3.525, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.35, 8.55], size: [0.6, 0.6], yaw: 0}
  - {center: [1.725, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 9.3], size: [0.15, 1.2], yaw: 0}
  - {center: [1.35, 8.925], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 9.075], size: [0.15, 0.45], yaw: 0}
  - {center: [4.05, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [2.025, 9.225], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 9.15], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.225, 9.675], size: [0.45, 0.15], yaw: 0}
  - {center: [3.675, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [3.45, 9.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [2.430603411, 10.5], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
