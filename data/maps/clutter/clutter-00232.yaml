format: formation-bench-map/1
name: clutter-00232
bounds: {min: [0, 0], max: [4.95, 11.1]}
obstacles:
  - {center: [3.075, 2.025], size: [0.75, 0.15], yaw: 0}
  - {center: [4.425, 2.175], size: [0.45, 0.45], yaw: 0}
  - {center: [2.925, 2.175], size: [0.75, 0.15], yaw: 0}
  - {center: [0.525, 2.475], size: [0.45, 0.45], yaw: 0}
  - {center: [2.85, 2.325], size: [0.6, 0.15], yaw: 0}
  - {center: [0.825, 2.475], size: [0.15, 0.15], yaw: 0}
  - {center: [2.775, 2.475], size: [0.45, 0.15], yaw: 0}
  - {center: [3.525, 2.625], size: [0.15, 0.45], yaw: 0}
  - {center: [4.5, 2.475], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 2.7], size: [0.15, 0.3], yaw: 0}
  - {center: [3.375, 2.775], size: [0.15, 0.45], yaw: 0}
  - {center: [3.675, 2.625], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 2.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.975, 3.675], size: [0.45, 0.75], yaw: 0}
  - {center: [3.675, 3.675], size: [0.15, 0.45], yaw: 0}
  - {center: [3.075, 4.05], size: [0.45, 0.3], yaw: 0}
  - {center: [3.375, 4.125], size: [0.15, 0.15], yaw: 0}
  - {center: [3.225, 4.275], size: [0.15, 0.15], yaw: 0}
  - {center: [3.825, 4.725], size: [0.45, 0.45], yaw: 0}
  - {center: [3.525, 4.875], size: [0.15, 0.45], yaw: 0}
  - {center: [3.75, 5.025], size: [0.3, 0.15], yaw: 0}
  - {center: [2.775, 5.4], size: [0.45, 0.3], yaw: 0}
  - {center: [2.475, 5.925], size: [0.15, 1.05], yaw: 0}
  - {center: [2.325, 6], size: [0.15, 0.9], yaw: 0}
  - {center: [2.7, 5.625], size: [0.3, 0.15], yaw: 0}
  - {center: [2.625, 5.775], size: [0.15, 0.15], yaw: 0}
  - {center: [3.525, 6], size: [0.45, 0.3], yaw: 0}
  - {center: [2.175, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.625, 6.3], size: [0.15, 0.6], yaw: 0}
  - {center: [3.225, 6.225], size: [0.15, 0.45], yaw: 0}
  - {center: [2.925, 6.375], size: [0.45, 0.45], yaw: 0}
  - {center: [3.375, 6.225], size: [0.15, 0.15], yaw: 0}
  - {center: [2.85, 6.675], size: [0.3, 0.15], yaw: 0}
  - {center: [3.225, 7.05], size: [0.45, 0.3], yaw: 0}
  - {center: [1.125, 7.275], size: [0.15, 0.45], yaw: 0}
  - {center: [2.85, 7.275], size: [0.3, 0.45], yaw: 0}
  - {center: [0.975, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [2.625, 7.35], size: [0.15, 0.3], yaw: 0}
  - {center: [3.15, 7.275], size: [0.3, 0.15], yaw: 0}
  - {center: [3.075, 7.425], size: [0.15, 0.15], yaw: 0}
  - {center: [0.3, 8.025], size: [0.3, 0.15], yaw: 0}
  - {center: [3.675, 9], size: [0.15, 0.6], yaw: 0}
  - {center: [3.525, 9], size: [0.15, 0.3], yaw: 0}
  - {center: [3.825, 9.15], size: [0.15, 0.6], yaw: 0}
  - {center: [2.25, 9.525], size: [0.3, 0.15], yaw: 0}
gates:
  - {name: row-1, from: [0.01, 2.5], to: [4.94, 2.5], bonus: 10}
  - {name: row-2, from: [0.01, 5], to: [4.94, 5], bonus: 10}
  - {name: row-3, from: [0.01, 7.5], to: [4.94, 7.5], bonus: 10}
goal: {position: [3.585474845, 10.5], tolerance: 0.3}
start:
  leader: {x: [2.175, 2.775], y: [1, 1.4], yaw: [1.170796327, 1.970796327]}
  follower_max_distance: 0.8
