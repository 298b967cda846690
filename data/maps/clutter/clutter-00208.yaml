format: formation-bench-map/1
name: clutter-00208
bounds: {min: [0, 0], max: [5.7, 10.8]}
obstacles:
  - {center: [0.9, 2.1], size: [1.5, 0.3], yaw: 0}
  - {center: [1.725, 2.55], size: [0.15, 0.9], yaw: 0}
  - {center: [0.45, 2.325], size: [0.3, 0.15], yaw: 0}
  - {center: [1.275, 2.325], size: [0.75, 0.15], yaw: 0}
  - {center: [4.2, 2.55], size: [0.3, 0.6], yaw: 0}
  - {center: [1.35, 2.475], size: [0.6, 0.15], yaw: 0}
  - {center: [3.975, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 2.625], size: [0.45, 0.15], yaw: 0}
  - {center: [1.875, 3.3], size: [0.15, 1.5], yaw: 0}
  - {center: [1.575, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [2.025, 3.375], size: [0.15, 1.05], yaw: 0}
  - {center: [4.275, 3], size: [0.15, 0.3], yaw: 0}
  - {center: [1.725, 3.675], size: [0.15, 0.75], yaw: 0}
  - {center: [3.075, 3.525], size: [0.15, 0.45], yaw: 0}
  - {center: [1.575, 3.75], size: [0.15, 0.6], yaw: 0}
  - {center: [2.925, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 3.525], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 3.75], size: [0.15, 0.3], yaw: 0}
  - {center: [1.35, 4.65], size: [0.3, 0.3], yaw: 0}
  - {center: [4.875, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 4.875], size: [0.45, 0.15], yaw: 0}
  - {center: [4.725, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 4.875], size: [0.15, 0.15], yaw: 0}
  - {center: [2.325, 5.025], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 5.925], size: [0.15, 0.45], yaw: 0}
  - {center: [4.35, 5.925], size: [0.3, 0.45], yaw: 0}
  - {center: [5.4, 6], size: [0.3, 0.6], yaw: 0}
  - {center: [1.275, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [1.575, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 5.925], size: [0.15, 0.15], yaw: 0}
  - {center: [5.175, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [5.625, 6], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 6.675], size: [0.15, 0.45], yaw: 0}
  - {center: [0.375, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [0.675, 6.675], size: [0.15, 0.15], yaw: 0}
  - {center: [4.125, 7.05], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 7.275], size: [0.45, 0.75], yaw: 0}
  - {center: [4.275, 7.125], size: [0.15, 0.15], yaw: 0}
  - {center: [4.725, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [5.325, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 7.425], size: [0.3, 0.45], yaw: 0}
  - {center: [3.225, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [1.5, 8.025], size: [0.3, 0.75], yaw: 0}
  - {center: [3.075, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [5.025, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [1.275, 8.175], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 8.025], size: [0.15, 0.45], yaw: 0}
  - {center: [1.125, 8.175], size: [0.15, 0.45], yaw: 0}
  - {center: [4.425, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [1.425, 8.475], size: [0.15, 0.15], yaw: 0}
  - {center: [4.875, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [4.725, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [5.025, 9.45], size: [0.15, 0.3], yaw: 0}
  - {center: [0.3, 9.525], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [5.69, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [5.69, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [5.69, 7.5], bonus: 10}
goal: {position: [1.047279238, 10.2], tolerance: 0.3}
start:
  leader: {x: [2.55, 3.15], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
