# unknown root key
colour: red
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
