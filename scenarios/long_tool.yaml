# A 0.30 m tool and a deep insertion (60 mm below the incision point). The trocar is lowered to
# z = 0.15 m so that the longer tool's tip starts outside the body at the default joints.
name: long_tool                  # file-name token, used in output names
mode: dynamic                    # kinematic | dynamic
duration: 60                     # s, upper bound; the run ends earlier at the path's end
control:
  # gains for a 1 kHz dynamic loop (not the paper's dead-beat kinematic gains)
  period: 0.001                  # s, control period
  lambda: 20                     # 1/s, alignment (RCM) gain, for the 1 kHz dynamic loop
  approach_gain: 1.0             # 1/s, tip-to-incision gain in the approach phase
  entry_alignment_gain: 1.0      # 1/s, approach: turn the tool about R onto the path entry
  beta: -5                       # 1/s, return-to-path gain (negative)
  v_tissue: 0.003                # m/s, speed along the path
  approach_tolerance: 1.0e-4     # m
physics:
  timestep: 0.001                # s, MuJoCo step
robot:
  initial_q: [0, -0.3, 0, -2.2, 0, 2.0, 0.8]   # rad, joints 1..7
tool:
  length: 0.30                   # m, flange to tip
  radius: 0.003                  # m
trocar:
  position: [0.55, 0.0, 0.15]    # m, world: the incision point (initial tip 67 mm above it)
  normal: [0, 0, 1]              # outward normal, world
  stiffness: 500                 # N/m
  damping: 5                     # N s/m
path:
  frame: trocar
  type: polyline
  corner_radius: 0.003           # m, corners rounded with 3 mm arcs (a sharp corner jolts the arm)
  points:                        # m, trocar frame: 30 mm straight, then down to 60 mm depth
    - [0.000, 0.000,  0.000]
    - [0.000, 0.000, -0.010]
    - [0.000, 0.000, -0.030]
    - [0.004, 0.002, -0.040]
    - [0.006, 0.006, -0.050]
    - [0.003, 0.008, -0.060]
expect:                          # exit 4 when missed; each band is 1.5x the value measured
                                 # with control.limits enforce (2026-12-22, docs/command-limits.md)
  admissible: true               # every joint command within its velocity, acceleration, jerk limits
  path_progress_min: 1.0         # the whole path is followed
  rcm_error_max: 9e-7          # m, measured 6.01e-07
  rcm_error_rms: 2.5e-7          # m, measured 1.69e-07
  path_error_rms: 6.9e-6         # m, measured 4.6e-06
