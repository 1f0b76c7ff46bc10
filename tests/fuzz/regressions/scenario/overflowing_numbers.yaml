name: x
mode: kinematic
duration: 1e400
seed: -0
path:
  type: polyline
  points: [[0,0,0],[0,0,nan]]
