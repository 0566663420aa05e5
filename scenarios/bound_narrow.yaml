name: bound_narrow
description: "Bounding with the left-right foot spacing narrowed to 10 cm for 20 s (paper Sec. V-E)"
robot: cheetah3
duration_s: 24
seed: 1
estimator: kalman
initial: lying

commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: bound}
  - {t_s: 2.5, vx_mps: 0.5, stance_width_m: 0.10, ramp_s: 1.5}
expect:
  no_fall: true
  max_abs_roll_deg: 20
  max_abs_pitch_deg: 20
  windows:
    - {from_s: 4.0, to_s: 24.0, vx_mps: [0.4, 0.6], vy_mps: [-0.2, 0.2]}
