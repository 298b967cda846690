format: formation-bench-map/1
name: shifted_vertical_wall_top_door
bounds: {min: [-4, 10], max: [4, 19.5]}
obstacles:
  - {center: [0, 9.95], size: [8.2, 0.1], yaw: 0}       # bottom wall
  - {center: [-4.05, 14], size: [0.1, 8], yaw: 0}       # left wall
  - {center: [4.05, 14], size: [0.1, 8], yaw: 0}        # right wall
  - {center: [-0.95, 18.05], size: [6.3, 0.1], yaw: 0}  # top wall left of the door (door x in [2.2, 3.2])
  - {center: [3.65, 18.05], size: [0.9, 0.1], yaw: 0}    # top wall right of the door
  - {center: [0, 11.25], size: [0.1, 2.5], yaw: 0}      # vertical inner wall, gap y in [12.5, 14.5]
  - {center: [0, 16.25], size: [0.1, 3.5], yaw: 0}
gates:
  - {name: gap, from: [0, 12.5], to: [0, 14.5], bonus: 10}
  - {name: door, from: [2.2, 18], to: [3.2, 18], bonus: 20}
goal: {position: [2.7, 18.7], tolerance: 0.3}
start:
  leader: {x: [-3, -2], y: [11, 17], yaw: [-0.785, 0.785]}
  follower_max_distance: 0.8
