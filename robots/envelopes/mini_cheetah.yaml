# The operating envelope of mini_cheetah: written by tools/envelope.py (do not edit; re-measure with
# `/usr/bin/python3 tools/envelope.py --robot mini_cheetah --write robots/envelopes/mini_cheetah.yaml`).
# Each limit held on at least 19 of 20 sensor-noise seeds (Kalman estimator, lying start);
# the transition guard clamps every command to it (src/cmpc/control/envelope.hpp).
robot: mini_cheetah
seeds: 20
min_held: 19
measured_at: "41a1497"
gaits:
  stand: {body_height_m: [0.193, 0.322], entry: {vx_mps: 0.12, vy_mps: 0.12, yaw_rate_dps: 24.9}}
  trot:
    vx_mps: [-2, 2]
    vy_mps: 1.5
    yaw_rate_dps: 480
    body_height_m: [0.226, 0.29]
    entry: {vx_mps: 2.41, vy_mps: 1.2, yaw_rate_dps: 299}
  flying_trot:
    vx_mps: [-2, 3]
    vy_mps: 1.75
    yaw_rate_dps: 480
    body_height_m: [0.29, 0.29]
    entry: {vx_mps: 2.81, vy_mps: 1.61, yaw_rate_dps: 374}
  pace:
    vx_mps: [-1, 1.5]
    vy_mps: 1
    yaw_rate_dps: 360
    body_height_m: [0.29, 0.29]
    entry: {vx_mps: 2.41, vy_mps: 0.803, yaw_rate_dps: 299}
  bound:
    vx_mps: [-2, 2.5]
    vy_mps: 2
    yaw_rate_dps: 300
    body_height_m: [0.29, 0.29]
    entry: {vx_mps: 2.41, vy_mps: 0.803, yaw_rate_dps: 299}
  pronk:
    vx_mps: [-1.5, 1]
    vy_mps: 0
    yaw_rate_dps: 60
    body_height_m: [0.29, 0.322]
    entry: {vx_mps: 0.803, vy_mps: 0.401, yaw_rate_dps: 112}
  gallop:
    vx_mps: [-1.5, 1.5]
    vy_mps: 1.5
    yaw_rate_dps: 300
    body_height_m: [0.193, 0.322]
    entry: {vx_mps: 2.81, vy_mps: 0.803, yaw_rate_dps: 224}
