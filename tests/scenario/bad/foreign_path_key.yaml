# a helix key in a polyline path
path:
  radius: 0.004
  points: [[0, 0, 0], [0, 0, -0.01]]
