# the approach's tip speed cap must be > 0 m/s
control:
  max_tip_speed: 0
path:
  points: [[0, 0, 0], [0, 0, -0.01]]
