# A generated helix: 15 mm straight entry, a 4 mm radial lead-in, then 2 turns of radius 4 mm
# descending 4 mm per turn (~70 mm of path in total, 23 mm deep); corners rounded (3 mm).
name: helix-dynamic              # file-name token, used in output names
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
  position: [0.55, 0.0, 0.25]    # m, world: the incision point
  normal: [0, 0, 1]              # outward normal, world
path:
  frame: trocar                  # helix and circle paths are generated in the trocar frame
  type: helix
  corner_radius: 0.003           # m, corners rounded with 3 mm arcs (a sharp corner jolts the arm)
  entry_depth: 0.015             # m, straight entry along -z before the helix
  radius: 0.004                  # m, helix radius
  pitch: 0.004                   # m per turn, descent per turn
  turns: 2                       # number of turns
  points_per_turn: 64            # polyline points per turn
expect:                          # exit 4 when missed; each band is 1.5x the value measured
                                 # with control.limits enforce (2026-12-22, docs/command-limits.md)
  admissible: true               # every joint command within its velocity, acceleration, jerk limits
  path_progress_min: 1.0         # the whole path is followed
  rcm_error_max: 2.7e-6          # m, measured 1.81e-06
  rcm_error_rms: 1.3e-6          # m, measured 9.14e-07
  path_error_rms: 7.1e-6         # m, measured 5.07e-06
