# control.limits is enforce or report
control:
  limits: enforced
path:
  points: [[0, 0, 0], [0, 0, -0.01]]
