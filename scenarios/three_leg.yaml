name: three_leg
description: "Walking on three legs (front right held up) at 0.5 m/s for 10 s"
robot: cheetah3
duration_s: 13
seed: 1
estimator: kalman
initial: lying

commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: three_leg}
  - {t_s: 3.0, vx_mps: 0.5, ramp_s: 1.0}
expect:
  no_fall: true
  max_abs_roll_deg: 15
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 6.0, to_s: 13.0, vx_mps: [0.45, 0.55]}
