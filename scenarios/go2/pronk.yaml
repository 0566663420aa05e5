# Pronking in place (Go2's envelope lists the pronk in place only: at 0.5 m/s it held on 15 of
# 20 noise seeds). Its feet land up to 55 ms before the scheduled stance; the contact observer
# takes gravity from the accelerometer (robots/go2.yaml, docs/robot.md), without which it rolled
# over on 15 of 20 seeds. Measured: 51% of the time airborne, roll under 1 deg, pitch 8.5 deg.
name: go2_pronk
description: "Go2: pronking in place for 20 s"
robot: go2
duration_s: 22
seed: 1
estimator: kalman
initial: lying
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: pronk}
expect:
  no_fall: true
  max_abs_roll_deg: 15
  max_abs_pitch_deg: 15
  windows:
    - {from_s: 4.0, to_s: 22.0, vx_mps: [-0.2, 0.2], vy_mps: [-0.2, 0.2], airborne_fraction: [0.3, 1.0]}  # it jumps: about half the time in flight
