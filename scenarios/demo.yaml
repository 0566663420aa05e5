name: demo
description: "The demo: Cheetah 3 stands up, trots forward at 1 m/s, turns, and stands again (`make demo`)"
robot: cheetah3
duration_s: 12
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 1.0, ramp_s: 1.0}
  - {t_s: 6.0, vx_mps: 0.5, yaw_rate_dps: 60, ramp_s: 1.0}
  - {t_s: 9.0, vx_mps: 0.0, yaw_rate_dps: 0, ramp_s: 1.0}
  - {t_s: 10.5, gait: stand}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 10
  windows:
    - {from_s: 4.0, to_s: 6.0, vx_mps: [0.9, 1.1]}
    - {from_s: 7.5, to_s: 9.0, yaw_rate_dps: [50, 70]}
