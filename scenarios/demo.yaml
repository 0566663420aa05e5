name: demo
description: "The demo (for now the stand-up: lying -> nominal stance, then holding). `make demo` runs it"
robot: cheetah3
duration_s: 5
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
expect:
  no_fall: true
  max_abs_roll_deg: 5
  max_abs_pitch_deg: 5
  windows:
    - {from_s: 2.0, to_s: 5.0, z_m: [0.43, 0.47], max_abs_roll_deg: 2, max_abs_pitch_deg: 2, vx_mps: [-0.02, 0.02], vy_mps: [-0.02, 0.02]}
  min_z_m: 0.43
  max_z_m: 0.47
