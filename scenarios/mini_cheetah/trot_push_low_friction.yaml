name: mini_cheetah_trot_push_low_friction
description: "Mini Cheetah: trot at 1 m/s on friction 0.4, pushed sideways with 6 N s (0.67 m/s); the MPC's mu follows the slips"
robot: mini_cheetah
duration_s: 9
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.4
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 1.0, ramp_s: 1.0}
disturbances:
  - {t_s: 5.0, type: push, force_N: [0, 60, 0], duration_s: 0.1, point_body_m: [0, 0, 0]}
# 20 noise seeds (cmpc sweep ... --runs 20 --vary noise): 20/20 survive, worst roll 30.8 deg;
# with controller_overrides.friction.enabled=false (mu 0.6 throughout) 10/20 survive.
expect:
  no_fall: true
  max_abs_roll_deg: 35
  max_abs_pitch_deg: 35
  windows:
    - {from_s: 8.0, to_s: 9.0, vx_mps: [0.8, 1.2], vy_mps: [-0.3, 0.3]}
