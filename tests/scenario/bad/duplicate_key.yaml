# the same key twice
control:
  beta: -10
  beta: -5
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
