description: the shipped leader as it is meant to run (leader.pt behind its follower shield, with stall recovery)
controller: dqn
settings:
  model: data/models/leader.pt
  shield: 1
  recover: 1
