description: the shipped leader for a follower it knows only roughly (shipped, its shield predicting with the follower's delay estimated online and a 5 cm rim margin)
controller: dqn
settings:
  model: data/models/leader.pt
  shield: 1
  recover: 1
  estimate: 1
  rim_margin: 0.05
  margin_lag: 0.1
