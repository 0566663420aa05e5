name: bound_turn
description: "Bounding while turning in place at 180 deg/s (paper Sec. V-E)"
robot: cheetah3
duration_s: 9
seed: 1
estimator: kalman
initial: lying

commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: bound}
  - {t_s: 2.5, yaw_rate_dps: 180, ramp_s: 1.5}
expect:
  no_fall: true
  max_abs_roll_deg: 20
  max_abs_pitch_deg: 20
  windows:
    - {from_s: 6.0, to_s: 9.0, yaw_rate_dps: [162, 198]}
  # in place: the body ends within 0.25 m of where it started
  min_x_m: -0.25
  max_x_m: 0.25
  min_y_m: -0.25
  max_y_m: 0.25
