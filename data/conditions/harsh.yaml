# About twice realistic: a follower barely calibrated, a noisy tracker and worn drives.
name: harsh
follower:
  delay: [0, 8]         # decisions, uniform; nominal 4
  gain_spread: 0.4
  limit_spread: 0.2
sensing:
  lidar_noise_m: 0.04
  lidar_dropout: 0.04
  follower_position_noise_m: 0.1
  follower_heading_noise_deg: 6
actuation:
  noise: 0.1
