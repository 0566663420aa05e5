# Blind trot over rough ground (heights to 3 cm). Passes with the Kalman estimator on terrain seeds
# 1-10 and sensor-noise seeds 1-6.
name: rough_trot
description: "Trot at 0.5 m/s over 3 cm rough ground"
robot: cheetah3
duration_s: 10
seed: 1
estimator: kalman
initial: lying
terrain:
  features:
    - {type: rough, amplitude_m: 0.03, region_m: [1.0, 8.0, -1.5, 1.5], seed: 4}
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 0.5, ramp_s: 1.0}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 10
  min_x_m: 3.0
  windows:
    - {from_s: 6.0, to_s: 10.0, vx_mps: [0.4, 0.6], vy_mps: [-0.15, 0.15]}
