format: formation-bench-map/1
name: clutter-00274
bounds: {min: [0, 0], max: [5.1, 10.5]}
obstacles:
  - {center: [4.05, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.15, 2.85], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 3.075], size: [0.15, 0.75], yaw: 0}
  - {center: [2.775, 3.15], size: [0.15, 0.6], yaw: 0}
  - {center: [3.075, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 3.675], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 5.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [3.375, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 5.85], size: [0.45, 0.3], yaw: 0}
  - {center: [0.75, 6.15], size: [0.3, 0.3], yaw: 0}
  - {center: [4.725, 6.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 6.9], size: [0.3, 0.9], yaw: 0}
  - {center: [3.975, 6.975], size: [0.15, 0.75], yaw: 0}
  - {center: [4.425, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [0.9, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [0.675, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 7.425], size: [0.15, 0.45], yaw: 0}
  - {center: [1.275, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 7.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 8.4], size: [0.15, 0.3], yaw: 0}
  - {center: [4.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 9.225], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.09, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.09, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.09, 7.5], bonus: 10}
goal: {position: [1.037813828, 9.9], tolerance: 0.3}
start:
  leader: {x: [2.25, 2.85], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
