# every acceleration limit must be > 0 rad/s^2
robot:
  limits:
    acceleration: [15, -7.5, 10, 12.5, 15, 20, 20]
path:
  points: [[0, 0, 0], [0, 0, -0.01]]
