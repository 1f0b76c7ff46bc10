# broken indentation on line 4
control:
  lambda: 10
 beta: -10
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
