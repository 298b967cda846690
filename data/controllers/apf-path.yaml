description: APF on path guidance, tuned on suite-family rooms outside the suite
controller: apf
settings:
  path: 1
  lookahead: 0.8
  path_margin: 0.25
