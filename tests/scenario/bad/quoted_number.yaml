# a quoted number is a string
trocar:
  damping: "5"
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
