format: formation-bench-map/1
name: wide_room_right_door
bounds: {min: [0, 0], max: [11.5, 7]}
obstacles:
  - {center: [5, -0.05], size: [10.2, 0.1], yaw: 0}   # bottom wall
  - {center: [5, 7.05], size: [10.2, 0.1], yaw: 0}    # top wall
  - {center: [-0.05, 3.5], size: [0.1, 7], [9, 3.5], size: [2, 0.1], yaw: 0}
gates:
  - {name: gap, from: [6, 3.5], to: [8, 3.5], bonus: 10}
  - -0.05], si8
