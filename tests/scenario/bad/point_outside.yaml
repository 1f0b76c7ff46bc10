# a point above the tissue (z > 0 in the trocar frame)
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, 0.003]]
