name: three_leg_at_speed
description: "three_leg asked for from a flying trot at 1.5 m/s (the stick at 0.5 m/s): the flying trot slows to three_leg's entry speed first, then three_leg speeds up at its own rate limit (issue 19)"
robot: cheetah3
duration_s: 10
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: flying_trot}
  - {t_s: 2.3, vx_mps: 1.5, ramp_s: 1.0}
  - {t_s: 4.5, gait: three_leg, vx_mps: 0.5}
expect:
  no_fall: true
  max_abs_roll_deg: 20               # three_leg rolls up to ~17 deg speeding up after the switch (20 seeds)
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 3.5, to_s: 4.5, vx_mps: [1.4, 1.6]}
    - {from_s: 8.0, to_s: 10.0, vx_mps: [0.42, 0.58]}   # three legs on 0.8 friction slip at the pyramid corners and the felt friction lowers mu: 0.5 m/s within 16%
