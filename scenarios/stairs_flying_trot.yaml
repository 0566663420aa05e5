# The paper's stair test (Sec. V-C): flying trot up 4 full-size steps and down again, 15 pieces
# of debris, blind (the controller feels the steps through its feet; only the swing height is
# raised, by command). The descent is the hard part: a front foot aimed at the last felt ground
# must reach the next step down. Two things made it work: the pitch reference follows the felt
# slope up to 20 deg, and on a descent steeper than that the COM is lowered so the front hips keep
# the body height above the felt plane (locomotion.lower_on_descent; before it the front knees
# straightened in the air one step above the ground).
# Robustness, not only this seed (debris seed via `--set 'terrain.features[1].seed=N'`, sensor
# noise via `--seed N`, N = 1-40 each): 69/80 runs hold every check below, 7/80 fall (most on the
# last two steps down: a foot catches at lift-off and the trunk rolls); `cmpc sweep
# scenarios/stairs_flying_trot.yaml --runs 100 --vary terrain_seed` (both seeds random): 93/100
# survive (95% CI 86-97%), 90/100 hold every check. tests/cli/stairs_sweep.sh keeps a 20-run
# sweep at 70% survival or more in `make test`. Before the two changes: 37% of the runs fell.
# The paper's robot descended once in the two attempts that reached the top.
# Pitch up to 40 deg is allowed: the stairs' own slope is 29.5 deg and the nose-down reference 20.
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
  max_abs_pitch_deg: 40
  min_x_m: 5.6
