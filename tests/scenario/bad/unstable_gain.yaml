# lambda*period = 3 > 2: the discrete loop diverges
mode: kinematic
control:
  period: 0.1
  lambda: 30
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
