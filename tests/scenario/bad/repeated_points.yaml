# a repeated point (zero-length segment)
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0, 0, -0.01], [0, 0.004, -0.02]]
