# Tissue surface tilted by 30 deg about the world y-axis, the outward normal leaning towards the
# robot base; the path is given in the trocar frame, so it tilts with the surface.
name: tilted_normal              # file-name token, used in output names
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
  position: [0.55, 0.0, 0.25]    # m, world: the incision point (the initial tip is 86 mm outside)
  normal: [-0.5, 0.0, 0.8660254037844386]   # outward normal, world: 30 deg from +z towards -x
  stiffness: 500                 # N/m, lateral mount stiffness
  damping: 5                     # N s/m
path:
  frame: trocar                  # +x is world x projected onto the tilted tissue plane
  type: polyline
  corner_radius: 0.003           # m, corners rounded with 3 mm arcs (a sharp corner jolts the arm)
  points:                        # m, trocar frame: 5 mm entry along -z, ~55 mm in total
    - [0.000, 0.000,  0.000]
    - [0.000, 0.000, -0.005]
    - [0.004, 0.002, -0.012]
    - [0.007, 0.006, -0.019]
    - [0.005, 0.011, -0.026]
    - [0.000, 0.012, -0.032]
    - [-0.004, 0.008, -0.038]
    - [-0.005, 0.003, -0.044]
expect:                          # exit 4 when missed; each band is 1.5x the value measured
                                 # with control.limits enforce (2026-12-22, docs/command-limits.md)
  admissible: true               # every joint command within its velocity, acceleration, jerk limits
  path_progress_min: 1.0         # the whole path is followed
  rcm_error_max: 4.7e-6          # m, measured 3.16e-06
  rcm_error_rms: 1.2e-6          # m, measured 8.56e-07
  path_error_rms: 7.5e-6         # m, measured 5.29e-06
