# Bounding at 2 m/s, k = 10, front feet in stance.
name: bound
gait: bound
phase: 0.02
state: {rpy_deg: [0.0, -3.0, 0.0], p_m: [0.0, 0.0, 0.45], v_mps: [2.0, 0.0, -0.2], omega_dps: [0.0, 20.0, 0.0]}
command: {vx_mps: 2.0, vy_mps: 0.0, yaw_rate_dps: 0.0, body_height_m: 0.45}
