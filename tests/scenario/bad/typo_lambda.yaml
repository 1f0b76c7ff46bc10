# typo in a control key
control:
  lamda: 10
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
