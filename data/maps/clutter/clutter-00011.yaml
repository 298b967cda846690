format: formation-bench-map/1
name: clutter-00011
bounds: {min: [0, 0], max: [5.7, 11.4]}
obstacles:
  - {center: [2.325, 2.1], size: [0.45, 0.3], yaw: 0}
  - {center: [3.825, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [4.95, 2.1], size: [0.3, 0.3], yaw: 0}
  - {center: [2.025, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 2.325], size: [0.15, 0.15], yaw: 0}
  - {center: [0.975, 3.6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.175, 3.6], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 3.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.05, 3.825], size: [0.3, 0.15], yaw: 0}
  - {center: [3.45, 4.125], size: [0.3, 0.15], yaw: 0}
  - {center: [2.025, 4.5], size: [0.15, 0.3], yaw: 0}
  - {center: [1.875, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 4.575], size: [0.15, 0.15], yaw: 0}
  - {center: [4.35, 4.575], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 4.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 6], size: [0.3, 0.3], yaw: 0}
  - {center: [0.975, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [0.825, 6.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.125, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.725, 7.125], size: [0.15, 0.75], yaw: 0}
  - {center: [1.575, 6.975], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 7.2], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.825, 8.55], size: [0.45, 0.3], yaw: 0}
  - {center: [0.525, 8.775], size: [0.15, 0.45], yaw: 0}
  - {center: [0.75, 8.775], size: [0.3, 0.15], yaw: 0}
  - {center: [0.675, 8.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 9.525], size: [0.3, 0.45], yaw: 0}
  - {center: [1.725, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 9.6], size: [0.15, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [5.69, 10], bonus: 10}
goal: {position: [2.62067855, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
