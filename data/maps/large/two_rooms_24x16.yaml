format: formation-bench-map/1
name: two_rooms_24x16
bounds: {min: [0, 0], max: [24, 16]}
obstacles:
  - {center: [12, -0.05], size: [24, 0.1], yaw: 0}
  - {center: [12, 16.05], size: [24, 0.1], yaw: 0}
  - {center: [-0.05, 8], size: [0.1, 16], yaw: 0}
  - {center: [24.05, 8], size: [0.1, 16], yaw: 0}
  - {center: [12, 4], size: [0.2, 8], yaw: 0}
  - {center: [12, 13.5], size: [0.2, 5], yaw: 0}
  - {center: [6, 10], size: [2, 2], yaw: 0.7}
  - {center: [18, 6], size: [3, 1], yaw: 0.2}
gates:
  - {name: gap, from: [12, 8], to: [12, 11], bonus: 10}
goal: {position: [22, 14], tolerance: 0.3}
start:
  leader: {x: [1, 3], y: [1, 3], yaw: [0, 1.5]}
  follower_max_distance: 0.8
