# A scenario file with every key, commented: copy it, keep what you need, delete the rest.
# `cmpc run scenarios/template/TEMPLATE.yaml` runs it as it is (tests/cli/template.sh checks that,
# and that every key `cmpc config --scenario` lists appears here). The full table of keys, units,
# defaults and ranges is docs/scenarios.md. Units are in the names (_s seconds, _m metres,
# _mps m/s, _dps deg/s, _deg degrees, _N newtons, _kg); velocities are in the heading frame
# (the trunk's yaw only: x forward, y left). Unknown keys are errors.
# This folder is not scanned by the suite (`cmpc suite scenarios`, `make test`'s scenario.* tests).

name: template                      # required: the output folder out/<name>/ (letters, digits, _ - .)
description: "Every scenario key once: stand up, trot forward, a push"   # optional free text
robot: cheetah3                     # optional: robots/<robot>.yaml, or a path ending in .yaml (relative to this file)
duration_s: 6.0                     # required: simulated seconds, in (0, 3600]
seed: 1                             # optional (default 1): sensor noise and terrain seeds; `--seed N` overrides it
estimator: kalman                   # optional (default kalman): kalman (IMU + encoders) or ground_truth
initial: lying                      # optional (default lying): lying stands up first (~1.5 s); standing starts in the stance

robot_overrides:                    # optional: the simulated robot differs from the robot file
  payload_kg: 0.0                   # unmodeled mass fixed to the trunk (the MPC does not know it)
  payload_offset_body_m: [0.0, 0.0, 0.0]   # where the payload sits, body frame
  joint_velocity_limit_radps: 21.0  # no-load joint speed of the torque-speed line, in (0, 500]
  joint_torque_limit_Nm: 250.0      # joint torque limit, both directions, in (0, 5000]
  sensor_noise_scale: 1.0           # multiplies every noise and bias of the robot file's sensors (0: perfect sensors)

controller_overrides:               # optional: any key of config/controller.yaml (`cmpc config` lists them)
  leg_control:
    swing_natural_frequency_hz: 10.0
  mpc.alpha: 1.0e-6                 # dotted keys work too

terrain:                            # optional: flat ground when absent
  friction: 0.8                     # ground friction (contact friction = min(foot, ground)); default 0.8
  features:                         # composed onto flat ground, in order; here all far ahead of the robot
    - type: slope                   # rises along +x from start_x_m over length_m, then stays level
      angle_deg: 5.0                # in (-60, 60); negative descends
      start_x_m: 30.0
      length_m: 2.0
      width_m: 2.0                  # optional (default 200): centred on y = 0
    - type: stairs                  # features after a slope start from the height it reached
      steps: 2
      rise_m: 0.10
      run_m: 0.30
      start_x_m: 35.0
      width_m: 1.5
      descend: true                 # optional: a top landing, then as many steps down
      landing_m: 1.0                # optional (default 1.0): the top landing's length
    - type: debris                  # boxes dropped in a region, seeded
      count: 3                      # optional (default 0)
      size_m: [0.02, 0.05]          # edge length [min, max]
      region_m: [40.0, 41.0, -0.5, 0.5]   # [x0, x1, y0, y1]
      seed: 3                       # optional: default derived from the scenario's seed
      loose: false                  # optional: free bodies instead of fixed boxes
    - type: rough                   # a smooth seeded heightfield, 0..amplitude_m above the ground
      amplitude_m: 0.02
      region_m: [45.0, 46.0, -0.5, 0.5]
      seed: 4                       # optional: default derived from the scenario's seed
      cell_m: 0.02                  # optional (default 0.05): heightfield grid spacing
      feature_m: 0.2                # optional (default 0.25): spacing of the random control points

commands:                           # the operator's command over time; each entry holds until the next
  - {t_s: 0.0, gait: stand}         # gaits: stand, trot, flying_trot, pace, bound, pronk, gallop, three_leg
  - {t_s: 2.0, gait: trot}          # a gait change takes effect at the end of the current gait's cycle (docs/scenarios.md)
  - t_s: 2.5                        # fields an entry leaves out carry on (each with its own ramp)
    vx_mps: 0.5                     # forward, heading frame (before any entry: 0)
    vy_mps: 0.0                     # left, heading frame (0)
    yaw_rate_dps: 0.0               # turn rate (0)
    body_height_m: 0.45             # trunk COM height (the robot file's nominal_stance.body_height_m)
    swing_height_m: 0.10            # swing foot apex (0.10)
    stance_width_m: 0.0             # left-right foot spacing (0: the robot's nominal)
    ramp_s: 1.0                     # optional (default 0): linear ramp from the values in progress

disturbances:                       # optional: forces on the trunk
  - t_s: 4.5                        # start
    type: push                      # the only type
    force_N: [0.0, 100.0, 0.0]      # force
    duration_s: 0.1                 # how long it acts
    point_body_m: [0.0, 0.0, 0.0]   # optional: application point, body frame (default the COM)
    frame: world                    # optional: world (default) or body, the frame of force_N

expect:                             # optional: each key present is one check; exit 1 when one fails
  no_fall: true                     # default true: a fall fails the run (below 40% of the nominal height, |roll| or |pitch| over 60 deg, trunk on the ground); false allows one
  max_abs_roll_deg: 15              # over the whole run
  max_abs_pitch_deg: 15
  min_x_m: 0.5                      # final trunk position bounds
  max_x_m: 3.0
  min_y_m: -0.5
  max_y_m: 0.5
  min_z_m: 0.35
  max_z_m: 0.55
  final_yaw_deg: [-10, 10]          # [lo, hi]
  max_mpc_failures: 0               # MPC updates allowed to fail
  windows:                          # means of the true state over [from_s, to_s]; each present field is a check
    - from_s: 5.0
      to_s: 6.0                     # > from_s
      vx_mps: [0.4, 0.6]            # [min, max] of the window mean, heading frame
      vy_mps: [-0.3, 0.3]
      yaw_rate_dps: [-10, 10]
      z_m: [0.40, 0.50]             # trunk COM height, world
      height_m: [0.40, 0.50]        # trunk COM height above the terrain under it
      roll_deg: [-5, 5]
      pitch_deg: [-5, 5]
      max_abs_roll_deg: 10          # largest |roll| within the window
      max_abs_pitch_deg: 10
      airborne_fraction: [0, 0.05]  # of the window's ticks with no foot on the ground: a trot never flies (a pronk about half the time)
