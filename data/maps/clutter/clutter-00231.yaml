format: formation-bench-map/1
name: clutter-00231
bounds: {min: [0, 0], max: [5.7, 10.65]}
obstacles:
  - {center: [0.45, 2.1], size: [0.6, 0.3], yaw: 0}
  - {center: [0.6, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [0.75, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [1.725, 2.55], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 2.7], size: [0.45, 0.3], yaw: 0}
  - {center: [0.825, 2.925], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 3.975], size: [0.45, 0.45], yaw: 0}
  - {center: [0.825, 4.125], size: [0.15, 0.45], yaw: 0}
  - {center: [0.6, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [5.25, 6.075], size: [0.3, 0.15], yaw: 0}
  - {center: [1.875, 6.825], size: [0.45, 0.45], yaw: 0}
  - {center: [1.725, 7.275], size: [0.45, 0.45], yaw: 0}
  - {center: [1.65, 7.575], size: [0.3, 0.15], yaw: 0}
  - {center: [5.4, 8.55], size: [0.3, 0.3], yaw: 0}
  - {center: [5.175, 8.625], size: [0.15, 0.15], yaw: 0}
  - {center: [5.325, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 9.375], size: [0.45, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [2.175319045, 10.05], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
