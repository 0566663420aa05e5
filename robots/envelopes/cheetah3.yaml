# PROVISIONAL (one seed): the single-seed top speeds of docs/results.md at c945d60, conservative
# elsewhere. tools/envelope.py replaces this file with the 20-seed measurement.
robot: cheetah3
seeds: 1
min_held: 1
measured_at: "c945d60"
gaits:
  stand: {body_height_m: [0.35, 0.5], entry: {vx_mps: 0.15, vy_mps: 0.15, yaw_rate_dps: 20}}
  trot:
    vx_mps: [-1.0, 2.5]
    vy_mps: 1.0
    yaw_rate_dps: 240
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 3.0, vy_mps: 1.5, yaw_rate_dps: 240}
  flying_trot:
    vx_mps: [-1.0, 3.5]
    vy_mps: 1.0
    yaw_rate_dps: 300
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 3.5, vy_mps: 2.0, yaw_rate_dps: 300}
  pace:
    vx_mps: [-0.5, 3.0]
    vy_mps: 0.5
    yaw_rate_dps: 240
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 3.0, vy_mps: 1.0, yaw_rate_dps: 240}
  bound:
    vx_mps: [-0.5, 3.0]
    vy_mps: 0.5
    yaw_rate_dps: 240
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 3.0, vy_mps: 1.0, yaw_rate_dps: 240}
  pronk:
    vx_mps: [-0.5, 1.0]
    vy_mps: 0.5
    yaw_rate_dps: 90
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 1.0, vy_mps: 0.5, yaw_rate_dps: 90}
  gallop:
    vx_mps: [0.0, 3.5]
    vy_mps: 0.5
    yaw_rate_dps: 90
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 3.5, vy_mps: 1.0, yaw_rate_dps: 180}
  three_leg:
    vx_mps: [-0.2, 1.0]
    vy_mps: 0.2
    yaw_rate_dps: 20
    body_height_m: [0.40, 0.50]
    entry: {vx_mps: 0.2, vy_mps: 0.2, yaw_rate_dps: 20}
