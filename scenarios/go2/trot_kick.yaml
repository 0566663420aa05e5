name: go2_trot_kick
description: "Go2: kicked sideways while trotting (225 N for 0.1 s, 1.40 m/s of the body's sideways velocity)"
robot: go2
duration_s: 8
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 0.5, ramp_s: 1.0}
disturbances:
  - {t_s: 5.0, type: push, force_N: [0, 225, 0], duration_s: 0.1, point_body_m: [0, 0, 0]}
expect:
  no_fall: true
  max_abs_roll_deg: 15
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 5.08, to_s: 5.14, vy_mps: [1.0, 3.0]}
    - {from_s: 7.0, to_s: 8.0, vy_mps: [-0.3, 0.3]}
