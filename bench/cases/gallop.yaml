# Galloping at 3 m/s, k = 16 (the gallop's cycle split into 16 steps).
name: gallop
gait: gallop
horizon: 16
phase: 0.1
state: {rpy_deg: [1.0, -2.0, 0.0], p_m: [0.0, 0.0, 0.45], v_mps: [2.9, 0.0, 0.0], omega_dps: [0.0, 10.0, 0.0]}
command: {vx_mps: 3.0, vy_mps: 0.0, yaw_rate_dps: 0.0, body_height_m: 0.45}
