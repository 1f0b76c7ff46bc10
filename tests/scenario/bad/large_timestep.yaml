# MuJoCo's step must be at most 10 ms (the world model refuses more): named at load, by key
physics:
  timestep: 0.05
control:
  period: 0.05
path:
  points: [[0, 0, 0], [0, 0, -0.01]]
