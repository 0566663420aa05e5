name: pace
description: "Pacing at 1.0 m/s"
robot: cheetah3
duration_s: 9
seed: 1
estimator: kalman
initial: lying

commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: pace}
  - {t_s: 2.5, vx_mps: 1.0, ramp_s: 1.5}
expect:
  no_fall: true
  max_abs_roll_deg: 15
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 6.0, to_s: 9.0, vx_mps: [0.9, 1.1]}
