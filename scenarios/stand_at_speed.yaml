name: stand_at_speed
description: "B (stand) at 2 m/s: the flying trot decelerates first (transitions.decel_mps2) and stand is entered only when the body is still (issue 19)"
robot: cheetah3
duration_s: 9
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: flying_trot}
  - {t_s: 2.3, vx_mps: 2.0, ramp_s: 1.5}
  - {t_s: 5.0, gait: stand, vx_mps: 0.0}
expect:
  no_fall: true
  max_abs_roll_deg: 15
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 4.0, to_s: 5.0, vx_mps: [1.8, 2.2]}
    - {from_s: 8.0, to_s: 9.0, vx_mps: [-0.05, 0.05], z_m: [0.42, 0.48]}
