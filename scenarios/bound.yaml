name: bound
description: "Bounding at 2.5 m/s: 90 ms stance, 210 ms swing (paper Sec. V-E)"
robot: cheetah3
duration_s: 10
seed: 1
estimator: kalman
initial: lying

commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: bound}
  - {t_s: 2.5, vx_mps: 2.5, ramp_s: 3.0}
expect:
  no_fall: true
  max_abs_roll_deg: 20
  max_abs_pitch_deg: 20
  windows:
    - {from_s: 7.0, to_s: 10.0, vx_mps: [2.25, 2.75]}
