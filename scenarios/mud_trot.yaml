name: mud_trot
description: "Trotting at 1 m/s on friction 0.35 (mud)"
robot: cheetah3
duration_s: 9
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.35
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 1.0, ramp_s: 1.5}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 10
  windows:
    - {from_s: 6.0, to_s: 9.0, vx_mps: [0.9, 1.1]}
