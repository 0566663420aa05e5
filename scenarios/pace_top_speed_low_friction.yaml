# A pace commanded to its top speed on a slippery floor (friction 0.4, the MPC plans with mu = 0.6):
# the felt friction (estimate/friction_estimate.hpp) shrinks the envelope's speed limits
# (transitions.envelope_follows_friction), so the robot slows down instead of falling. On 20 noise
# seeds (`cmpc sweep ... --runs 20 --vary noise`) 20/20 survive; with
# controller_overrides.transitions.envelope_follows_friction=false 16/20 (docs/results.md,
# "Operating envelope"). The command (3 m/s) is clamped to the envelope's 2.5 m/s first.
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
  max_abs_roll_deg: 30
  max_abs_pitch_deg: 30
  windows:
    - {from_s: 12.0, to_s: 14.0, vx_mps: [1.2, 2.55]}
