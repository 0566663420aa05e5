# wip: not robust yet. Debris seeds 1-20 (`--set terrain.features[1].seed=N`): kalman passes
# 15/20 (fails 9, 14: falls on the last steps down, 11.4-11.6 s; 5: a fall at 12.6 s; 16: a fall
# on the first steps, 7.0 s; 17: max pitch 51 deg); ground truth passes 18/20 (19, 20 fall on the
# way down). The committed seed 3 passes with both.
# With debris seed 3 and the sensor-noise seed varied (`--seed N`, 1-20) kalman passes 9/20
# (seeds 21-40: 6/20) and ground truth 12/20: the descent is sensitive to small perturbations, so
# a pass on one seed says little. (Before the estimator ignored feet pushing on nothing: kalman
# 13/20 debris, 4/20 noise, 4/20 noise seeds 21-40.)
# Tried without gain (kalman, both sweeps): late-contact reach speed 1.0-1.5 m/s, max late reach
# 0.25 m, pitch_follows_slope 0.5 or 0, footholds_follow_slope 0.5 (all worse).
# Why the reach settings do nothing: on the way down a foot aimed at the felt (upper) ground is
# declared down in the air by the near-ground rule, loses contact 10 ms later and is declared down
# again on the next tick (it is still near the believed ground), so it cycles 10 ms stance push /
# 1 ms reach until it lands. That push is what gets the foot down in time: letting only a felt
# touch-down land a foot that lost contact gives 0-1/20 (debris) even with a 1.5-3 m/s reach, 0-3/20
# when only while descending. Also worse (debris / noise): a late foot reaching under this swing's
# foothold instead of the next one's (0/20, 1/20); ground height from force-confirmed feet only
# (7/20, 5/20); estimator trusting only feet whose observer force is above threshold (7/20, 10/20;
# latched per stance 8/20, 5/20); slowing down while a foot is lost (misses min_x). A swing that
# begins with the foot still in the air starts from a stale lift-off point (a real bug), but
# fixing it changes no run: with the cycle above the foot is always "down" when a swing begins.
# Pass patterns reshuffle by several seeds under small changes; 20 seeds barely resolve a change.
name: stairs_flying_trot
description: "Flying trot up 4 full-size steps (0.17 m rise, 0.30 m run) and down again, 15 pieces of debris, blind"
robot: cheetah3
duration_s: 16
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.8
  features:
    - {type: stairs, steps: 4, rise_m: 0.17, run_m: 0.30, start_x_m: 1.0, width_m: 1.5, descend: true, landing_m: 1.0}
    - {type: debris, count: 15, size_m: [0.02, 0.05], region_m: [1.0, 4.4, -0.5, 0.5], seed: 3}
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: flying_trot, swing_height_m: 0.22}
  - {t_s: 2.5, vx_mps: 0.5, ramp_s: 1.0}
expect:
  no_fall: true
  max_abs_roll_deg: 30
  max_abs_pitch_deg: 35
  min_x_m: 5.6
