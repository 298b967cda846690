description: the shipped leader as it is meant to run (leader.pt behind its follower shield)
controller: dqn
settings:
  model: data/models/leader.pt
  shield: 1
  recover: 1
  wait: 0.5
  wait_speed: 0.31
  pace: 1
  berth_q: 1.5
  berth: 0.25
  berth_pair: 1
  margin_lag: 0.1
  hurry: 0.5
