# robot.limits.jerk must list one value per joint (7)
robot:
  limits:
    jerk: [7500, 3750, 5000, 6250, 7500, 10000]
path:
  points: [[0, 0, 0], [0, 0, -0.01]]
