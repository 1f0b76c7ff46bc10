# physics.integrator: a MuJoCo 3 name that rcmsim does not know
name: bad
mode: dynamic
physics:
  integrator: implicitfst
path:
  points: [[0, 0, 0], [0, 0, -0.01]]
