format: formation-bench-map/1
name: clutter-00054
bounds: {min: [0, 0], max: [4.65, 11.4]}
obstacles:
  - {center: [0.45, 2.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.3, 2.4], size: [0.3, 0.9], yaw: 0}
  - {center: [0.6, 2.175], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 2.475], size: [0.15, 0.75], yaw: 0}
  - {center: [2.55, 2.475], size: [0.3, 0.45], yaw: 0}
  - {center: [3.525, 2.475], size: [0.15, 0.45], yaw: 0}
  - {center: [2.325, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 2.7], size: [0.3, 0.6], yaw: 0}
  - {center: [2.625, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [1.875, 3.975], size: [0.15, 0.75], yaw: 0}
  - {center: [1.725, 3.975], size: [0.15, 0.45], yaw: 0}
  - {center: [2.025, 4.05], size: [0.15, 0.6], yaw: 0}
  - {center: [3.9, 4.5], size: [0.3, 0.3], yaw: 0}
  - {center: [2.625, 5.4], size: [0.45, 0.9], yaw: 0}
  - {center: [2.25, 5.4], size: [0.3, 0.6], yaw: 0}
  - {center: [2.925, 5.7], size: [0.15, 0.3], yaw: 0}
  - {center: [2.325, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 7.275], size: [0.15, 2.25], yaw: 0}
  - {center: [3.825, 6.525], size: [0.15, 0.45], yaw: 0}
  - {center: [4.125, 7.425], size: [0.15, 2.25], yaw: 0}
  - {center: [3.675, 6.525], size: [0.15, 0.15], yaw: 0}
  - {center: [4.275, 7.5], size: [0.15, 2.1], yaw: 0}
  - {center: [1.575, 6.825], size: [0.15, 0.45], yaw: 0}
  - {center: [1.725, 6.825], size: [0.15, 0.15], yaw: 0}
  - {center: [4.425, 7.2], size: [0.15, 0.9], yaw: 0}
  - {center: [0.375, 7.35], size: [0.15, 0.9], yaw: 0}
  - {center: [0.225, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [0.525, 7.5], size: [0.15, 0.9], yaw: 0}
  - {center: [3.825, 7.725], size: [0.15, 1.35], yaw: 0}
  - {center: [3.675, 7.725], size: [0.15, 1.05], yaw: 0}
  - {center: [3.525, 7.5], size: [0.15, 0.3], yaw: 0}
  - {center: [0.675, 7.65], size: [0.15, 0.3], yaw: 0}
  - {center: [2.55, 7.725], size: [0.3, 0.45], yaw: 0}
  - {center: [2.325, 7.725], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 8.025], size: [0.15, 0.75], yaw: 0}
  - {center: [2.625, 8.1], size: [0.15, 0.3], yaw: 0}
  - {center: [2.925, 8.175], size: [0.15, 0.15], yaw: 0}
  - {center: [0.9, 9.45], size: [0.3, 1.5], yaw: 0}
  - {center: [0.675, 9.45], size: [0.15, 1.2], yaw: 0}
  - {center: [1.125, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [0.525, 9.45], size: [0.15, 0.9], yaw: 0}
  - {center: [2.775, 9.075], size: [0.45, 0.15], yaw: 0}
  - {center: [3.375, 9.3], size: [0.15, 0.6], yaw: 0}
  - {center: [0.375, 9.375], size: [0.15, 0.45], yaw: 0}
  - {center: [3, 9.3], size: [0.6, 0.3], yaw: 0}
  - {center: [3.525, 9.3], size: [0.15, 0.3], yaw: 0}
  - {center: [4.275, 9.45], size: [0.45, 0.3], yaw: 0}
  - {center: [1.5, 9.525], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 9.525], size: [0.45, 0.15], yaw: 0}
  - {center: [1.275, 9.675], size: [0.45, 0.15], yaw: 0}
  - {center: [3.15, 9.675], size: [0.3, 0.15], yaw: 0}
  - {center: [4.275, 9.675], size: [0.15, 0.15], yaw: 0}
  - {center: [1.2, 9.975], size: [0.3, 0.45], yaw: 0}
  - {center: [3.075, 9.825], size: [0.15, 0.15], yaw: 0}
  - {center: [1.425, 10.125], size: [0.15, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.64, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.64, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.64, 7.5], bonus: 10}
  - {name: row-4, from: [0.01, 10], to: [4.64, 10], bonus: 10}
goal: {position: [2.593147277, 10.8], tolerance: 0.3}
start:
  leader: {x: [2.025, 2.625], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
