# a trocar 2 m away from the arm
trocar:
  position: [2.0, 0.0, 0.25]
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
