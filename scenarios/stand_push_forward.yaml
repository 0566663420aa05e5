name: stand_push_forward
description: "A 60 N s push forward on a standing robot: its capture point leaves the support polygon, it steps (trot, zero velocity command) to catch itself and stands again when settled (issue 19)"
robot: cheetah3
duration_s: 7
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
disturbances:
  - {t_s: 3.0, type: push, force_N: [600, 0, 0], duration_s: 0.1}
expect:
  no_fall: true
  max_abs_roll_deg: 20
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 6.0, to_s: 7.0, vx_mps: [-0.05, 0.05], vy_mps: [-0.05, 0.05], z_m: [0.42, 0.48]}
