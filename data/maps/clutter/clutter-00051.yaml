format: formation-bench-map/1
name: clutter-00051
bounds: {min: [0, 0], max: [4.95, 10.8]}
obstacles:
  - {center: [0.3, 4.275], size: [0.3, 0.15], yaw: 0}
  - {center: [2.925, 4.95], size: [0.15, 0.6], yaw: 0}
  - {center: [2.775, 5.025], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 4.95], size: [0.15, 0.3], yaw: 0}
  - {center: [4.575, 5.025], size: [0.45, 0.45], yaw: 0}
  - {center: [3.75, 5.475], size: [0.6, 0.75], yaw: 0}
  - {center: [4.125, 5.55], size: [0.15, 0.6], yaw: 0}
  - {center: [3.375, 5.7], size: [0.15, 0.6], yaw: 0}
  - {center: [4.35, 5.475], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [4.425, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.925, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [3.6, 5.925], size: [0.3, 0.15], yaw: 0}
  - {center: [0.525, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.2, 6.525], size: [0.3, 0.45], yaw: 0}
  - {center: [0.375, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 6.6], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 6.75], size: [0.15, 0.3], yaw: 0}
  - {center: [0.375, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [3.825, 7.575], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.725], size: [0.45, 0.45], yaw: 0}
  - {center: [4.425, 7.95], size: [0.15, 0.6], yaw: 0}
  - {center: [4.2, 8.1], size: [0.3, 0.3], yaw: 0}
  - {center: [4.275, 8.325], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [1.275, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.575, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [1.8, 9.45], size: [0.3, 0.3], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.752287699, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
