format: formation-bench-map/1
name: hard
bounds: {min: [0, 0], max: [9.5, 8]}
obstacles:
  - {center: [4, -0.05], size: [8.2, 0.1], yaw: 0}
  - {center: [4, 8.05], size: [8.2, 0.1], yaw: 0}
  - {center: [-0.05, 4], size: [0.1, 8], yaw: 0}
  - {center: [8.05, 2.75], size: [0.1, 5.5], yaw: 0}
  - {center: [8.05, 7.25], size: [0.1, 1.5], yaw: 0}
  - {center: [1.5, 4], size: [3, 0.1], yaw: 0}
  - {center: [6.5, 4], size: [3, 0.1], yaw: 0}
gates:
  - {name: gap, from: [3, 4], to: [5, 4], bonus: 10}
  - {name: door, from: [8, 5.5], to: [8, 6.5], bonus: 20}
goal: {position: [8.7, 6], tolerance: 0.3}
start:
  leader: {x: [1, 7], y: [1, 2], yaw: [0.7853981634, 2.35619449]}
  follower_max_distance: 0.8
