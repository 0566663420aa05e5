# Fails: Go2's envelope (robots/envelopes/go2.yaml) does not list pronk (in place it held on 16
# of 20 noise seeds), so the guard refuses the switch (log bit 32) and the robot stands (airborne
# fraction 0; Cheetah 3's and Mini Cheetah's pronks fly 52% and 49% of the time). With the
# envelope off (controller_overrides.transitions.envelope_clamp: false) it rolls over on 12 of 20
# seeds: its feet land up to 55 ms before the scheduled stance, and the 60 N contact threshold
# (four feet share 158 N) detects them late and unevenly. With 20-40 N it holds 20/20 (roll under
# 1 deg), but the bound and the flying trot then fail.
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
