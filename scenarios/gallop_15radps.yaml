name: gallop_15radps
description: "Galloping to 2.5 m/s with the 15 rad/s legs of the paper's high-speed tests"
robot: cheetah3
duration_s: 12
seed: 1
estimator: kalman
initial: lying
robot_overrides:
  joint_velocity_limit_radps: 15
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: gallop}
  - {t_s: 2.5, vx_mps: 2.5, ramp_s: 5.0}
expect:
  no_fall: true
  max_abs_roll_deg: 20
  max_abs_pitch_deg: 20
  windows:
    - {from_s: 10.0, to_s: 12.0, vx_mps: [2.25, 2.75]}
