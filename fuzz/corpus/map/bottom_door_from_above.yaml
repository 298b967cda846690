format: formation-bench-map/1
name: bottom_door_from_above
bounds: {min: [0, -1.5], max: [8, 8]}
obstacles:
  - {center: [4, 8.05], size: [8.2, 0.1], yaw: 0}       # top wall
  - {center: [-0.05, 4], size: [0.1, 8], yaw: 0}        # left wall
  - {center: [8.05, 4], size: [0.1, 8], yaw: 0}         # right wall
  - {center: [2.7, -0.05], size: [5.6, 0.1], yaw: 0}    # bottom wall left of the door (door x in [5.5, 6.5])
  - {center: [7.3, -0.05], size: [1.6, 0.1], yaw: 0}    # bottom wall right of the door
  - {center: [0.5, 4.2], size: [1, 0.1], yaw: 0}        # inner wall, gap x in [1, 3]
  - {center: [5.5, 4.2], size: [5, 0.1], yaw: 0}
gates:
  - {name: gap, from: [1, 4.2], to: [3, 4.2], bonus: 10}
  - {name: door, from: [5.5, 0], to: [6.5, 0], bonus: 20}
goal: {position: [6, -0.7], tolerance: 0.3}
start:
  leader: {x: [1, 7], y: [6, 7], yaw: [-2.356, -0.785]}
  follower_max_distance: 0.8
