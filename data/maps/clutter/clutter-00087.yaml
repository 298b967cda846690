format: formation-bench-map/1
name: clutter-00087
bounds: {min: [0, 0], max: [5.7, 11.55]}
obstacles:
  - {center: [3.075, 2.025], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [0.3, 3.075], size: [0.3, 0.45], yaw: 0}
  - {center: [0.525, 3.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [0.375, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [3.075, 3.6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.775, 3.825], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [4.2, 3.975], size: [0.3, 0.45], yaw: 0}
  - {center: [2.925, 4.575], size: [0.45, 0.45], yaw: 0}
  - {center: [5.4, 6.75], size: [0.3, 0.6], yaw: 0}
  - {center: [4.725, 6.975], size: [0.45, 0.45], yaw: 0}
  - {center: [5.325, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 7.275], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [5.175, 7.875], size: [0.45, 0.45], yaw: 0}
  - {center: [3.15, 8.175], size: [0.3, 0.15], yaw: 0}
  - {center: [5.025, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.3, 8.325], size: [0.3, 0.15], yaw: 0}
  - {center: [0.9, 9.225], size: [0.3, 1.05], yaw: 0}
  - {center: [0.675, 9.225], size: [0.15, 0.75], yaw: 0}
  - {center: [1.125, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 9.075], size: [0.15, 0.15], yaw: 0}
  - {center: [4.65, 9.075], size: [0.6, 0.15], yaw: 0}
  - {center: [4.8, 9.225], size: [0.6, 0.15], yaw: 0}
  - {center: [5.175, 9.375], size: [0.45, 0.15], yaw: 0}
  - {center: [5.325, 9.675], size: [0.45, 0.45], yaw: 0}
  - {center: [3.225, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 10.05], size: [0.45, 0.3], yaw: 0}
  - {center: [5.325, 9.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [3.225, 10.2], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 10.275], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [4.585060577, 10.95], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
