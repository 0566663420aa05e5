# wip: a harder variant of scenarios/stairs_flying_trot.yaml (up only, larger loose debris of
# 3-10 cm on and before the stairs, 0.6 m/s). With the Kalman estimator
# (`--set estimator=kalman`) it passes on this seed, but `cmpc sweep scenarios/wip/stairs_debris.yaml
# --runs 20 --vary terrain_seed --set estimator=kalman` survives 16/20; with ground truth this
# seed falls. Kept out of make test until it is as robust as the main stairs scenario.
name: stairs_debris
description: "Flying trot up 4 full-size stairs (0.17 m x 0.30 m) blind, with 15 pieces of loose debris on and before them (paper Sec. V-B)"
robot: cheetah3
duration_s: 12
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.8
  features:
    - {type: stairs, steps: 4, rise_m: 0.17, run_m: 0.30, start_x_m: 3.0, width_m: 1.5}
    - {type: debris, count: 15, size_m: [0.03, 0.10], region_m: [1.5, 4.0, -0.5, 0.5], seed: 3, loose: true}
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, gait: flying_trot, vx_mps: 0.6, ramp_s: 1.0, swing_height_m: 0.2}
expect:
  no_fall: true
  min_x_m: 4.5
  min_z_m: 0.98
