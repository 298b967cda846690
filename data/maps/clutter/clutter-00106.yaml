format: formation-bench-map/1
name: clutter-00106
bounds: {min: [0, 0], max: [4.5, 10.8]}
obstacles:
  - {center: [0.675, 2.4], size: [0.45, 0.9], yaw: 0}
  - {center: [0.375, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.975, 2.55], size: [0.15, 0.6], yaw: 0}
  - {center: [0.225, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 3.45], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [4.35, 3.525], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.9, 5.325], size: [0.6, 1.05], yaw: 0}
  - {center: [0.975, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [3.525, 5.4], size: [0.15, 0.9], yaw: 0}
  - {center: [4.275, 5.325], size: [0.15, 0.75], yaw: 0}
  - {center: [0.825, 5.325], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 5.475], size: [0.15, 0.75], yaw: 0}
  - {center: [3.375, 5.475], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 5.55], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 5.925], size: [0.45, 0.15], yaw: 0}
  - {center: [0.75, 6.675], size: [0.3, 0.45], yaw: 0}
  - {center: [1.05, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.6, 7.125], size: [0.3, 1.05], yaw: 0}
  - {center: [0.975, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 6.9], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [0.225, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.425, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [2.1, 8.25], size: [0.6, 0.3], yaw: 0}
  - {center: [2.025, 8.475], size: [0.45, 0.15], yaw: 0}
  - {center: [4.05, 9.15], size: [0.3, 0.6], yaw: 0}
  - {center: [3.825, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.675, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 9.525], size: [0.45, 0.15], yaw: 0}
  - {center: [3.975, 9.525], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.49, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.49, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.49, 7.5], bonus: 10}
goal: {position: [2.283606366, 10.2], tolerance: 0.3}
start:
  leader: {x: [1.95, 2.55], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
