description: the OMPL Reeds-Shepp leader that predicts its follower (RRT*, 6 plans)
controller: ompl
settings:
  predict: 1
