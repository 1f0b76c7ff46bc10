# a name that is not a file-name token
name: my run/1
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
