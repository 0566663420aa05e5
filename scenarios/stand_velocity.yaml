name: stand_velocity
description: "A velocity command in stand steps: the stand gait with the stick pushed forward, then sideways and turning, walks in the stepping gait (trot) and stands again when the command is zero and the body still (issue 19)"
robot: cheetah3
duration_s: 8
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, vx_mps: 0.5}
  - {t_s: 4.0, vx_mps: 0.0, vy_mps: 0.3, yaw_rate_dps: 30}
  - {t_s: 5.5, vy_mps: 0.0, yaw_rate_dps: 0}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 10
  windows:
    - {from_s: 3.0, to_s: 4.0, vx_mps: [0.4, 0.6]}
    - {from_s: 4.8, to_s: 5.5, vy_mps: [0.2, 0.4], yaw_rate_dps: [20, 40]}
    - {from_s: 7.0, to_s: 8.0, vx_mps: [-0.05, 0.05], vy_mps: [-0.05, 0.05], z_m: [0.42, 0.48]}
