# rcmsim: a polyline with sharp corners, as a user would first write it: waypoints, no rounding
# (path.corner_radius 0) and every control gain at its default. The command limits are enforced
# (control.limits: enforce, the default): the tip slows through each corner as much as the
# arm's acceleration and jerk limits need, and turns there within control.corner_tolerance.
# docs/command-limits.md has the measured figures. Units are SI.
name: sharp_corners
mode: dynamic                    # MuJoCo plant, 1 kHz control (control.period default 0.001 s)
duration: 80                     # s, upper bound; the run ends at the path's end
path:
  frame: trocar                  # origin at the incision, +z outward (z < 0 is inside the body)
  type: polyline
  corner_radius: 0               # m, sharp corners (the default)
  # m: a 6 mm straight entry along -z, then six corners of 56, 76, 78, 74, 86 and 119 degrees
  points:
    - [0.000, 0.000, 0.000]
    - [0.000, 0.000, -0.006]
    - [0.006, 0.000, -0.010]
    - [0.006, 0.008, -0.014]
    - [-0.002, 0.008, -0.018]
    - [-0.002, 0.000, -0.024]
    - [0.003, -0.002, -0.022]
    - [0.003, 0.003, -0.027]
expect:                          # exit 4 when missed; each band is 1.5x the value measured
                                 # with control.limits enforce (2026-12-22, docs/command-limits.md)
  admissible: true               # every joint command within its velocity, acceleration, jerk limits
  path_progress_min: 1.0         # the whole path is followed
  rcm_error_max: 9.6e-6          # m, measured 6.45e-06
  rcm_error_rms: 2.8e-6          # m, measured 1.93e-06
  path_error_rms: 6.2e-6         # m, measured 4.18e-06
