# A soft trocar mount (100 N/m): the incision point moves more under lateral tool forces.
name: soft_trocar             # file-name token, used in output names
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
  length: 0.20                   # m, flange to tip
  radius: 0.003                  # m
trocar:
  position: [0.55, 0.0, 0.25]    # m, world: the nominal incision point
  normal: [0, 0, 1]              # outward normal, world
  stiffness: 100                  # N/m, lateral mount stiffness
  damping: 1                    # N s/m, lateral mount damping
  normal_stiffness: 100           # N/m, along the normal
  normal_damping: 1             # N s/m, along the normal
  clearance: 1.0e-4              # m, a tight trocar (0.1 mm): the shaft touches the ring
path:
  frame: trocar
  type: polyline
  corner_radius: 0.003           # m, corners rounded with 3 mm arcs (a sharp corner jolts the arm)
  points:                        # m, trocar frame: the default path (~64 mm)
    - [0.000,  0.000,  0.000]
    - [0.000,  0.000, -0.006]
    - [0.004,  0.000, -0.012]
    - [0.008,  0.005, -0.018]
    - [0.006,  0.011, -0.024]
    - [0.000,  0.013, -0.029]
    - [-0.006, 0.009, -0.034]
    - [-0.007, 0.002, -0.039]
    - [-0.002, -0.003, -0.043]
expect:                          # exit 4 when missed; each band is 1.5x the value measured
                                 # with control.limits enforce (2026-12-22, docs/command-limits.md)
  admissible: true               # every joint command within its velocity, acceleration, jerk limits
  path_progress_min: 1.0         # the whole path is followed
  rcm_error_max: 3.1e-6          # m, measured 2.11e-06
  rcm_error_rms: 1.2e-6          # m, measured 8.5e-07
  path_error_rms: 7.2e-6         # m, measured 4.96e-06
  trocar_force_max: 0.17        # N, measured 0.127
