# A pace commanded to its top speed on a slippery floor (friction 0.4, the MPC plans with mu = 0.6):
# the felt friction (estimate/friction_estimate.hpp) shrinks the envelope's speed limits
# (transitions.envelope_follows_friction), so the robot slows down instead of falling. On 10 noise
# seeds (`cmpc sweep ... --runs 10 --vary noise`) 10/10 survive; with
# controller_overrides.transitions.envelope_follows_friction=false fewer do (docs/reliability.md).
name: pace_top_speed_low_friction
description: "pace commanded to 3.0 m/s on friction 0.4: the felt friction slows it down"
robot: cheetah3
duration_s: 14
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.4
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: pace}
  - {t_s: 2.5, vx_mps: 3.0, ramp_s: 6.0}
expect:
  no_fall: true
  max_abs_roll_deg: 35          # a pace rolls (19 deg at 3 m/s on a grippy floor); here 29.7 (20 seeds: 24.5 at most)
  max_abs_pitch_deg: 30
  windows:
    - {from_s: 12.0, to_s: 14.0, vx_mps: [1.2, 2.55]}
