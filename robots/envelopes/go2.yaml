# The operating envelope of go2: written by tools/envelope.py (do not edit; re-measure with
# `/usr/bin/python3 tools/envelope.py --robot go2 --write robots/envelopes/go2.yaml`).
# Each limit held on at least 19 of 20 sensor-noise seeds (Kalman estimator, lying start);
# the transition guard clamps every command to it (src/cmpc/control/envelope.hpp).
robot: go2
seeds: 20
min_held: 19
measured_at: "41a1497"
gaits:
  stand: {body_height_m: [0.22, 0.367], entry: {vx_mps: 0.128, vy_mps: 0.128, yaw_rate_dps: 23.4}}
  trot:
    vx_mps: [-1.5, 2]
    vy_mps: 1.5
    yaw_rate_dps: 360
    body_height_m: [0.293, 0.33]
    entry: {vx_mps: 2.57, vy_mps: 1.28, yaw_rate_dps: 280}
  flying_trot:
    vx_mps: [-1, 1.5]
    vy_mps: 1.25
    yaw_rate_dps: 300
    body_height_m: [0.293, 0.33]
    entry: {vx_mps: 3, vy_mps: 1.71, yaw_rate_dps: 350}
  pace:
    vx_mps: [-0.5, 1]
    vy_mps: 0.25
    yaw_rate_dps: 180
    body_height_m: [0.33, 0.33]
    entry: {vx_mps: 2.57, vy_mps: 0.856, yaw_rate_dps: 280}
  bound:
    vx_mps: [-2, 1.5]
    vy_mps: 1.75
    yaw_rate_dps: 180
    body_height_m: [0.33, 0.33]
    entry: {vx_mps: 2.57, vy_mps: 0.856, yaw_rate_dps: 280}
  pronk:
    vx_mps: [0, 0]
    vy_mps: 0
    yaw_rate_dps: 0
    body_height_m: [0.293, 0.367]
    entry: {vx_mps: 0.856, vy_mps: 0.428, yaw_rate_dps: 105}
  gallop:
    vx_mps: [-1, 0]
    vy_mps: 0.75
    yaw_rate_dps: 420
    body_height_m: [0.33, 0.33]
    entry: {vx_mps: 3, vy_mps: 0.856, yaw_rate_dps: 210}
