description: the paper's full system alone (leader_per.pt, greedy, no shield)
controller: dqn
settings:
  model: data/models/leader_per.pt
