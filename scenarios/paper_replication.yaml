# Replication of the paper's kinematic experiment (Dahroug, Tamadazte, Andreff): the flange pose
# is integrated from the commanded twist (no dynamics) at the paper's sample time and gains.
# With an Euler step, lambda*period = 1 and beta*period = -1 are dead-beat.
name: paper_replication          # file-name token, used in output names
mode: kinematic                  # kinematic | dynamic
kinematic:
  integration: pose              # pose | joint: what the kinematic plant integrates
duration: 60                     # s, upper bound; the run ends earlier at the path's end
control:
  period: 0.1                    # s, the paper's sample time
  lambda: 10                     # 1/s, alignment gain
  approach_gain: 0.3             # 1/s, tip-to-incision gain in the approach phase
  beta: -10                      # 1/s, return-to-path gain (negative)
  v_tissue: 0.003                # m/s, speed along the path
  approach_tolerance: 1.0e-4     # m, approach ends within 0.1 mm of the incision point
robot:
  initial_q: [0, -0.3, 0, -2.2, 0, 2.0, 0.8]   # rad, joints 1..7
tool:
  length: 0.20                   # m, flange to tip
  radius: 0.003                  # m
trocar:
  position: [0.55, 0.0, 0.25]    # m, world: the incision point
  normal: [0, 0, 1]              # outward tissue normal, world
path:
  frame: trocar                  # points in the trocar frame (z < 0 inside the body)
  type: polyline
  # m: 5 mm straight entry along -z, then a 3D curve of ~56 mm in total, inside the sphere of
  # radius 20 mm centred 20 mm below the incision point
  points:
    - [0.000, 0.000,  0.000]
    - [0.000, 0.000, -0.005]
    - [0.003, 0.001, -0.009]
    - [0.006, 0.004, -0.013]
    - [0.007, 0.008, -0.017]
    - [0.005, 0.011, -0.021]
    - [0.001, 0.012, -0.025]
    - [-0.003, 0.010, -0.029]
    - [-0.005, 0.006, -0.033]
    - [-0.004, 0.002, -0.037]
    - [0.000, 0.000, -0.040]
expect:
  path_error_std: 2.6e-5         # m, the paper's path-following error standard deviation
  rcm_error_max: 1.0e-6          # m, the paper reports an RCM error of about zero
