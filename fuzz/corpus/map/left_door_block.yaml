format: formation-bench-map/1
name: left_door_block
bounds: {min: [-1.5, 0], max: [8, 8]}
obstacles:
  - {center: [4, -0.05], size: [8.2, 0.1], yaw: 0}    # bottom wall
  - {center: [4, 8.05], size: [8.2, 0.1], yaw: 0}     # top wall
  - {center: [8.05, 4], size: [0.1, 8], yaw: 0}       # right wall
  - {center: [-0.05, 2.9], size: [0.1, 5.8], yaw: 0}  # left wall below the door (door y in [5.8, 7.0])
  - {center: [-0.05, 7.5], size: [0.1, 1.0], yaw: 0}  # left wall above the door
  - {center: [2.75, 4.2], size: [5.5, 0.1], yaw: 0}   # inner wall, gap x in [5.5, 7.3]
  - {center: [7.65, 4.2], size: [0.7, 0.1], yaw: 0}
  - {center: [3.5, 6.0], size: [0.6, 0.6], yaw: 0.5}  # a rotated block in the upper room
gates:
  - {name: gap, from: [5.5, 4.2], to: [7.3, 4.2], bonus: 10}
  - {name: door, from: [0.0, 5.8], to: [0.0, 7.0], bonus: 20}
goal: {position: [-0.7, 6.4], tolerance: 0.3}
start:
  leader: {x: [1.0, 7.0], y: [1.0, 2.0], yaw: [0.785, 2.356]}
  follower_max_distance: 0.8
