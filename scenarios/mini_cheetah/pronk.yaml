name: mini_cheetah_pronk
description: "Mini Cheetah: pronking in place for 20 s"
robot: mini_cheetah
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
