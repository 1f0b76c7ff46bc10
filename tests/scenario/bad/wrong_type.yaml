# a sequence where a number is expected
trocar:
  stiffness: [500, 600]
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
