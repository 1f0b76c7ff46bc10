# six joint values for a 7-DOF arm
robot:
  initial_q: [0, -0.3, 0, -2.2, 0, 2.0]
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
