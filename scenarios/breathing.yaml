# breathing: default.yaml's arm, path and gains with a breathing patient. The trocar mount's
# anchor rises and falls 5 mm along the tissue normal at 0.25 Hz (15 breaths/min), the tissue
# and the path with it, and the controller estimates where the abdominal wall holds the
# incision from the tracked trocar and the wrist force (control.incision_estimate: measured).
# docs/disturbances.md has the sweeps around it. Every key is documented in
# docs/scenario-format.md; units are SI.
name: breathing                   # file-name token [A-Za-z0-9_.-]+, used in output names
mode: dynamic                    # kinematic | dynamic
duration: 40                     # s, upper bound; the run ends earlier at the path's end
control:
  # gains chosen for a 1 kHz dynamic loop (actuator bandwidth), NOT the paper's dead-beat
  # kinematic gains (lambda*period = 1 at 0.1 s): do not copy them between the two modes
  period: 0.001                  # s, control period
  lambda: 20                     # 1/s, alignment (RCM) gain, for the 1 kHz dynamic loop
  approach_gain: 1.0             # 1/s, tip-to-incision gain in the approach phase
  entry_alignment_gain: 1.0      # 1/s, approach: turn the tool about R onto the path entry
  beta: -5                       # 1/s, return-to-path gain (negative)
  v_tissue: 0.003                # m/s, tip speed along the path
  approach_tolerance: 1.0e-4     # m, approach ends when the tip is this close to the incision
  nullspace: analytic            # analytic | svd, null-space projector of the alignment task
  damping: 0.05                  # m, largest DLS damping (at a singular Jacobian; 0: none)
  joint_limit_gain: 0.2          # 1/s, joint-limit avoidance gain (self-motion; 0: off)
  incision_estimate: measured    # nominal | measured (trocar + wrist force) | tracker (trocar)
sensing:
  trocar_delay: 0                # s, age of the trocar reading (whole control periods)
  trocar_noise_std: 0            # m, white noise per axis on the trocar reading
  trocar_filter: 0.025           # s, time constant of the estimate's tracking filter
disturbance:
  trocar_motion:                 # a(t) = amplitude sin(2 pi frequency t + phase), trocar frame
    amplitude: [0, 0, 0.005]     # m, along the tissue normal (z of the trocar frame)
    frequency: 0.25              # Hz, 15 breaths per minute
    phase: 0                     # rad
seed: 1                          # every random draw (sensing noise) comes from this seed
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
  corner_radius: 0.003           # m, corners rounded with 3 mm arcs (a sharp corner jolts the arm)
  # m, trocar frame (z < 0 is inside the body): 6 mm straight entry along -z, then a smooth 3D
  # curve x = 5(1 - cos 2 pi t) mm, y = 8(1 - cos pi t) mm, z = -6 - 35 t mm, t in [0, 1], sampled
  # at 48 points (tangent to the entry at t = 0); 0.0508 m long in all
  points:
    - [0.000000, 0.000000, 0.000000]
    - [0.000000, 0.000000, -0.006000]
    - [0.000043, 0.000017, -0.006729]
    - [0.000170, 0.000068, -0.007458]
    - [0.000381, 0.000154, -0.008188]
    - [0.000670, 0.000273, -0.008917]
    - [0.001033, 0.000425, -0.009646]
    - [0.001464, 0.000609, -0.010375]
    - [0.001956, 0.000825, -0.011104]
    - [0.002500, 0.001072, -0.011833]
    - [0.003087, 0.001348, -0.012563]
    - [0.003706, 0.001653, -0.013292]
    - [0.004347, 0.001985, -0.014021]
    - [0.005000, 0.002343, -0.014750]
    - [0.005653, 0.002725, -0.015479]
    - [0.006294, 0.003130, -0.016208]
    - [0.006913, 0.003555, -0.016938]
    - [0.007500, 0.004000, -0.017667]
    - [0.008044, 0.004462, -0.018396]
    - [0.008536, 0.004939, -0.019125]
    - [0.008967, 0.005428, -0.019854]
    - [0.009330, 0.005929, -0.020583]
    - [0.009619, 0.006439, -0.021313]
    - [0.009830, 0.006956, -0.022042]
    - [0.009957, 0.007477, -0.022771]
    - [0.010000, 0.008000, -0.023500]
    - [0.009957, 0.008523, -0.024229]
    - [0.009830, 0.009044, -0.024958]
    - [0.009619, 0.009561, -0.025688]
    - [0.009330, 0.010071, -0.026417]
    - [0.008967, 0.010572, -0.027146]
    - [0.008536, 0.011061, -0.027875]
    - [0.008044, 0.011538, -0.028604]
    - [0.007500, 0.012000, -0.029333]
    - [0.006913, 0.012445, -0.030062]
    - [0.006294, 0.012870, -0.030792]
    - [0.005653, 0.013275, -0.031521]
    - [0.005000, 0.013657, -0.032250]
    - [0.004347, 0.014015, -0.032979]
    - [0.003706, 0.014347, -0.033708]
    - [0.003087, 0.014652, -0.034438]
    - [0.002500, 0.014928, -0.035167]
    - [0.001956, 0.015175, -0.035896]
    - [0.001464, 0.015391, -0.036625]
    - [0.001033, 0.015575, -0.037354]
    - [0.000670, 0.015727, -0.038083]
    - [0.000381, 0.015846, -0.038812]
    - [0.000170, 0.015932, -0.039542]
    - [0.000043, 0.015983, -0.040271]
    - [0.000000, 0.016000, -0.041000]
expect:                          # exit 4 when missed; each band is 1.5x the value measured
                                 # (2026-12-22, docs/disturbances.md)
  admissible: true               # every joint command within its velocity, acceleration, jerk limits
  path_progress_min: 1.0         # the whole path is followed
  rcm_error_trocar_max: 5.1e-6   # m, measured 3.46e-06
  rcm_error_max: 8.6e-6          # m, measured 5.77e-06
  trocar_force_max: 0.09         # N, measured 0.06
