# joint 4 at +0.5 rad: outside its limits [-3.0718, -0.0698] rad
robot:
  initial_q: [0, -0.3, 0, 0.5, 0, 2.0, 0.8]
path:
  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]
