description: the shipped network alone (leader.pt, greedy, no shield)
controller: dqn
settings:
  model: data/models/leader.pt
