# an empty path
path:
  points: []
