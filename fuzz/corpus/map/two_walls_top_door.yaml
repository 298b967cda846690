format: formation-bench-map/1
name: two_walls_top_door
bounds: {min: [0, 0], max: [8, 9.5]}
obstacles:
  - {center: [4, -0.05], size: [8.2, 0.1], yaw: 0}    # bottom wall
  - {center: [-0.05, 4], size: [0.1, 8], yaw: 0}      # left wall
  - {center: [8.05, 4], size: [0.1, 8], yaw: 0}       # right wall
  - {center: [2.45, 8.05], size: [5.1, 0.1], yaw: 0}  # top wall, left of the door (door x in [5, 6.2])
  - {center: [7.1, 8.05], size: [1.8, 0.1], yaw: 0}   # top wall, right of the door
  - {center: [2.25, 3.0], size: [4.5, 0.1], yaw: 0}   # first inner wall, gap x in [4.5, 6.5]
  - {center: [7.25, 3.0], size: [1.5, 0.1], yaw: 0}
  - {center: [0.5, 5.5], size: [1.0, 0.1], yaw: 0}    # second inner wall, gap x in [1, 3]
  - {center: [5.5, 5.5], size: [5.0, 0.1], yaw: 0}
gates:
  - {name: gap1, from: [4.5, 3.0], to: [6.5, 3.0], bonus: 10}
  - {name: gap2, from: [1.0, 5.5], to: [3.0, 5.5], bonus: 10}
  - {name: door, from: [5.0, 8.0], to: [6.2, 8.0], bonus: 20}
goal: {position: [5.6, 8.7], tolerance: 0.3}
start:
  leader: {x: [1.0, 7.0], y: [1.0, 2.0], yaw: [0.785, 2.356]}
  follower_max_distance: 0.8
