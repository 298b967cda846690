format: formation-bench-map/1
name: wide_room_right_door
bounds: {min: [0, 0], max: [11.5, 7]}
obstacles:
  - {center: [5, -0.05], size: [10.2, 0.1], yaw: 0}   # bottom wall
  - {center: [5, 7.05], size: [10.2, 0.1], yaw: 0}    # top wall
  - {center: [-0.05, 3.5], size: [0.1, 7], yaw: 0}    # left wall
  - {center: [10.05, 2.5], size: [0.1, 5], yaw: 0}    # right wall below the door (door y in [5, 6])
  - {center: [10.05, 6.5], size: [0.1, 1], yaw: 0}    # right wall above the door
  - {center: [3, 3.5], size: [6, 0.1], yaw: 0}        # inner wall, gap x in [6, 8]
  - {center: [9, 3.5], size: [2, 0.1], yaw: 0}
gates:
  - {name: gap, from: [6, 3.5], to: [8, 3.5], bonus: 10}
  - {name: door, from: [10, 5], to: [10, 6], bonus: 20}
goal: {position: [10.7, 5.5], tolerance: 0.3}
start:
  leader: {x: [1, 8], y: [1, 2], yaw: [0.785, 2.356]}
  follower_max_distance: 0.8
