# wip: not robust yet. On branch stairs (debris seeds 1-20, `--set terrain.features[1].seed=N`):
# kalman passes 13/20 (fails 9, 11, 13, 19, 20: a fall on the last steps down, 11.2-11.7 s;
# 16: a fall on the first steps, 6.8 s; 2: max pitch 35.1 deg); ground truth passes 18/20
# (19, 20 fall on the way down). The committed seed 3 passes with both.
# With debris seed 3 and the sensor-noise seed varied (`--seed N`, 1-20) kalman passes only 4/20
# and ground truth 12/20: the descent is sensitive to small perturbations, so a pass on one seed
# says little. Tried without gain (kalman, both sweeps): late-contact reach speed 1.0-1.5 m/s,
# max late reach 0.25 m, pitch_follows_slope 0.5 or 0, footholds_follow_slope 0.5 (all worse).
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
