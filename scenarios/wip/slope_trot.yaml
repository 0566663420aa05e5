name: slope_trot
description: "Trot at 0.6 m/s up a 10 degree slope and on along the level top"
robot: cheetah3
duration_s: 12
seed: 1
estimator: ground_truth
initial: lying
terrain:
  features:
    - {type: slope, angle_deg: 10, start_x_m: 2.0, length_m: 3.0}
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 0.6, ramp_s: 1.0}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  min_x_m: 5.5
  min_z_m: 0.95
