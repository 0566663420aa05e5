name: stand
description: "Balancing on four feet under the MPC for 10 s (paper Sec. V)"
robot: cheetah3
duration_s: 10
seed: 1
estimator: ground_truth
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
expect:
  no_fall: true
  max_abs_roll_deg: 2
  max_abs_pitch_deg: 2
  windows:
    - {from_s: 3.0, to_s: 10.0, z_m: [0.43, 0.47], max_abs_roll_deg: 2, max_abs_pitch_deg: 2}
