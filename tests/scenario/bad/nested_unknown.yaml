# unknown key in a nested map
output:
  free_camera:
    zoom: 2
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
