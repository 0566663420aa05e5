name: flying_trot_spin
description: "Flying trot spinning in place at 180 deg/s (paper Sec. V-B)"
robot: cheetah3
duration_s: 8
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: flying_trot}
  - {t_s: 2.5, yaw_rate_dps: 180, ramp_s: 1.0}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 10
  windows:
    - {from_s: 5.0, to_s: 8.0, yaw_rate_dps: [162, 198]}
  # in place: the body ends within 0.25 m of where it started
  min_x_m: -0.25
  max_x_m: 0.25
  min_y_m: -0.25
  max_y_m: 0.25
