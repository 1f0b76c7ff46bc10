# rcmsim default scenario: the dynamic (MuJoCo) plant, 1 kHz control, a 3D path of ~64 mm through
# the trocar. Every key is documented in docs/scenario-format.md; units are SI.
name: default                    # file-name token [A-Za-z0-9_.-]+, used in output names
mode: dynamic                    # kinematic | dynamic
duration: 40                     # s, upper bound; the run ends earlier at the path's end
control:
  # gains chosen for a 1 kHz dynamic loop (actuator bandwidth), NOT the paper's dead-beat
  # kinematic gains (lambda*period = 1 at 0.1 s): do not copy them between the two modes
  period: 0.001                  # s, control period
  lambda: 5                      # 1/s, alignment (RCM) gain
  approach_gain: 1.0             # 1/s, tip-to-incision gain in the approach phase
  beta: -5                       # 1/s, return-to-path gain (negative)
  v_tissue: 0.003                # m/s, tip speed along the path
  approach_tolerance: 1.0e-4     # m, approach ends when the tip is this close to the incision
  nullspace: analytic            # analytic | svd, null-space projector of the alignment task
  damping: 1.0e-3                # DLS damping factor of the joint-space inverse (0: none)
  joint_limit_gain: 1.0          # 1/s, joint-limit avoidance gain (secondary task; 0: off)
physics:
  timestep: 0.001                # s, MuJoCo step; control.period is a whole number of steps
robot:
  initial_q: [0, -0.3, 0, -2.2, 0, 2.0, 0.8]   # rad, joints 1..7 (tip starts 66 mm above)
tool:
  length: 0.20                   # m, flange to tip
  radius: 0.003                  # m, shaft radius
trocar:
  position: [0.55, 0.0, 0.25]    # m, world: the nominal incision point
  normal: [0, 0, 1]              # outward tissue normal (towards the robot), world, unit on load
  stiffness: 500                 # N/m, lateral mount stiffness
  damping: 5                     # N s/m, lateral mount damping
  clearance: 5.0e-4              # m, radial gap between the trocar ring and the shaft
watchdog:
  rcm_error_limit: 2.0e-3        # m, abort (exit 3) above this RCM error
  trocar_force_limit: 5          # N, abort (exit 3) above this trocar force
output:
  video: false                   # write an MP4 (ffmpeg)
  plots: true                    # write PNG plots
  width: 640                     # px, even
  height: 480                    # px, even
  fps: 30                        # frames per simulated second
  camera: overview               # overview | incision | free
  log_every: 1                   # control steps per CSV row
path:
  frame: trocar                  # trocar | world; trocar: origin at the incision, +z outward
  type: polyline                 # polyline | helix | circle | csv
  # m, trocar frame (z < 0 is inside the body): 6 mm straight entry along -z, then a 3D curve
  points:
    - [0.000,  0.000,  0.000]
    - [0.000,  0.000, -0.006]
    - [0.004,  0.000, -0.012]
    - [0.008,  0.005, -0.018]
    - [0.006,  0.011, -0.024]
    - [0.000,  0.013, -0.029]
    - [-0.006, 0.009, -0.034]
    - [-0.007, 0.002, -0.039]
    - [-0.002, -0.003, -0.043]
expect:                          # thresholds this run must meet (exit 4 otherwise)
  rcm_error_max: 5.0e-5          # m, largest RCM error during insertion
  path_error_rms: 2.6e-5         # m, RMS path-following error during insertion
