# a key of one section written at the root
stiffness: 300
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
