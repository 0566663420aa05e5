name: stand_up
description: Lying on the ground with folded legs, the start-up controller stands Cheetah 3 up to the nominal stance (0.45 m) and holds it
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
