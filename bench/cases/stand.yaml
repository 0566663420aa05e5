# Four feet on the ground, k = 10: balancing after a small disturbance.
name: stand
gait: stand
phase: 0.0
state: {rpy_deg: [2.0, -1.5, 0.0], p_m: [0.0, 0.0, 0.43], v_mps: [0.1, -0.05, 0.0], omega_dps: [5.0, 0.0, 0.0]}
command: {vx_mps: 0.0, vy_mps: 0.0, yaw_rate_dps: 0.0, body_height_m: 0.45}
