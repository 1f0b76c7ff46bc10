# negative mount stiffness
trocar:
  stiffness: -3
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
