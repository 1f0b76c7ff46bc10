# the path does not begin at the incision point
path:
  points: [[0.001, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
