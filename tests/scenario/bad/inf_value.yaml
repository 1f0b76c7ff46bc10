# infinity in a vector
trocar:
  position: [0.55, -.inf, 0.25]
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
