format: formation-bench-map/1
name: clutter-00179
bounds: {min: [0, 0], max: [4.95, 11.1]}
obstacles:
  - {center: [0.525, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [2.025, 2.1], size: [0.75, 0.3], yaw: 0}
  - {center: [3.075, 2.025], size: [0.45, 0.15], yaw: 0}
  - {center: [3.075, 2.175], size: [0.15, 0.15], yaw: 0}
  - {center: [1.95, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [0.45, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.125, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.975, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 3.3], size: [0.3, 0.3], yaw: 0}
  - {center: [3.675, 3.225], size: [0.15, 0.15], yaw: 0}
  - {center: [1.125, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [2.175, 3.375], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 4.35], size: [0.15, 0.6], yaw: 0}
  - {center: [0.525, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [0.825, 4.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [3.075, 4.875], size: [0.75, 0.45], yaw: 0}
  - {center: [2.625, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [3.15, 5.175], size: [0.6, 0.15], yaw: 0}
  - {center: [3.375, 5.325], size: [0.45, 0.15], yaw: 0}
  - {center: [3.45, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [0.825, 6.75], size: [0.15, 0.6], yaw: 0}
  - {center: [0.675, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.975, 6.9], size: [0.15, 0.6], yaw: 0}
  - {center: [1.125, 6.9], size: [0.15, 0.3], yaw: 0}
  - {center: [2.7, 6.9], size: [0.3, 0.3], yaw: 0}
  - {center: [4.05, 7.05], size: [0.3, 0.6], yaw: 0}
  - {center: [4.275, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [3.75, 7.875], size: [0.3, 0.75], yaw: 0}
  - {center: [3.525, 8.1], size: [0.15, 0.9], yaw: 0}
  - {center: [3.975, 7.875], size: [0.15, 0.45], yaw: 0}
  - {center: [0.675, 7.95], size: [0.45, 0.3], yaw: 0}
  - {center: [3.375, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.95], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 8.025], size: [0.15, 0.15], yaw: 0}
  - {center: [0.525, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [3.675, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [4.2, 9], size: [0.3, 0.9], yaw: 0}
  - {center: [3.975, 8.775], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 9.3], size: [0.15, 1.2], yaw: 0}
  - {center: [0.525, 9.075], size: [0.45, 0.15], yaw: 0}
  - {center: [0.525, 9.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 9.45], size: [0.45, 0.3], yaw: 0}
  - {center: [2.325, 9.675], size: [0.15, 0.45], yaw: 0}
  - {center: [4.275, 9.525], size: [0.15, 0.15], yaw: 0}
  - {center: [2.1, 9.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.575, 9.75], size: [0.15, 0.3], yaw: 0}
  - {center: [2.175, 9.825], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.580241871, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
