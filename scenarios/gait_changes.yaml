name: gait_changes
description: "Stand, trot, flying trot, trot, stand in one run"
robot: cheetah3
duration_s: 12
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 0.8, ramp_s: 1.0}
  - {t_s: 5.0, gait: flying_trot, vx_mps: 1.2, ramp_s: 1.0}
  - {t_s: 7.5, gait: trot, vx_mps: 0.5, ramp_s: 1.0}
  - {t_s: 9.5, vx_mps: 0.0, ramp_s: 0.5}
  - {t_s: 10.5, gait: stand}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 11.5, to_s: 12.0, vx_mps: [-0.1, 0.1], z_m: [0.40, 0.48]}
