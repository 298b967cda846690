# A follower known to within what a robot's datasheet and a short calibration give, and the
# sensing of a low-cost 2D LiDAR and an onboard follower tracker (SPEC section 10).
name: realistic
follower:
  delay: [2, 6]         # decisions (0.2 s each), uniform; nominal 4
  gain_spread: 0.2      # each PD gain uniform within +-20% of nominal
  limit_spread: 0.1     # speed and turn-rate limits uniform within +-10%
sensing:
  lidar_noise_m: 0.02   # standard deviation of each range
  lidar_dropout: 0.02   # share of rays that read their maximum
  follower_position_noise_m: 0.05   # per coordinate of the perceived follower pose
  follower_heading_noise_deg: 3
actuation:
  noise: 0.05           # v and w executed as v (1 + n), n ~ N(0, 0.05^2), both robots, each decision
