# The operating envelope of cheetah3: written by tools/envelope.py (do not edit; re-measure with
# `/usr/bin/python3 tools/envelope.py --robot cheetah3 --write robots/envelopes/cheetah3.yaml`).
# Each limit held on at least 19 of 20 sensor-noise seeds (Kalman estimator, lying start);
# the transition guard clamps every command to it (src/cmpc/control/envelope.hpp).
robot: cheetah3
seeds: 20
min_held: 19
measured_at: "41a1497"
gaits:
  stand: {body_height_m: [0.3, 0.525], entry: {vx_mps: 0.15, vy_mps: 0.15, yaw_rate_dps: 20}}
  trot:
    vx_mps: [-2, 2.5]
    vy_mps: 2
    yaw_rate_dps: 300
    body_height_m: [0.375, 0.525]
    entry: {vx_mps: 3, vy_mps: 1.5, yaw_rate_dps: 240}
  flying_trot:
    vx_mps: [-2, 3.5]
    vy_mps: 2
    yaw_rate_dps: 360
    body_height_m: [0.45, 0.525]
    entry: {vx_mps: 3.5, vy_mps: 2, yaw_rate_dps: 300}
  pace:
    vx_mps: [-1, 2.5]
    vy_mps: 2
    yaw_rate_dps: 300
    body_height_m: [0.375, 0.525]
    entry: {vx_mps: 3, vy_mps: 1, yaw_rate_dps: 240}
  bound:
    vx_mps: [-2, 3]
    vy_mps: 2
    yaw_rate_dps: 420
    body_height_m: [0.45, 0.525]
    entry: {vx_mps: 3, vy_mps: 1, yaw_rate_dps: 240}
  pronk:
    vx_mps: [-1, 3.5]
    vy_mps: 0.5
    yaw_rate_dps: 180
    body_height_m: [0.425, 0.45]
    entry: {vx_mps: 1, vy_mps: 0.5, yaw_rate_dps: 90}
  gallop:
    vx_mps: [-2, 3.5]
    vy_mps: 2
    yaw_rate_dps: 420
    body_height_m: [0.425, 0.5]
    entry: {vx_mps: 3.5, vy_mps: 1, yaw_rate_dps: 180}
  three_leg:
    vx_mps: [-1, 1.5]
    vy_mps: 1.25
    yaw_rate_dps: 120
    body_height_m: [0.4, 0.475]
    entry: {vx_mps: 0.2, vy_mps: 0.2, yaw_rate_dps: 20}
