# A three_leg commanded to its top speed on a slippery floor (friction 0.4, the MPC plans with mu = 0.6):
# the felt friction (estimate/friction_estimate.hpp) shrinks the envelope's speed limits
# (transitions.envelope_follows_friction), so the robot slows down instead of falling. On 20 noise
# seeds (`cmpc sweep ... --runs 20 --vary noise`) 20/20 survive; with
# controller_overrides.transitions.envelope_follows_friction=false 4/20. Sped up twice as fast
# (ramp_s: 3, three_leg's own rate limit) 16/20 survive (5/20 fixed): the slips must be felt
# before the speed is reached (docs/results.md, "Operating envelope").
name: three_leg_top_speed_low_friction
description: "three_leg commanded to 1.5 m/s on friction 0.4: the felt friction slows it down"
robot: cheetah3
duration_s: 14
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.4
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: three_leg}
  - {t_s: 2.5, vx_mps: 1.5, ramp_s: 6.0}
expect:
  no_fall: true
  max_abs_roll_deg: 30
  max_abs_pitch_deg: 30
  windows:
    - {from_s: 12.0, to_s: 14.0, vx_mps: [0.5, 1.3]}
