name: slope_cross
description: "Bound and pronk across a 15 deg ramp after turning on it, blind (the four-foot plane)"
robot: cheetah3
duration_s: 20
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.7
  features:
    - {type: slope, angle_deg: 15, start_x_m: 1.0, length_m: 5.0}
    - {type: slope, angle_deg: -15, start_x_m: 8.0, length_m: 5.0}
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 0.8, ramp_s: 0.5}
  - {t_s: 6.0, vx_mps: 0.0, ramp_s: 0.5}   # on the ramp, x about 2.4 m (0.37 m up)
  - {t_s: 6.5, gait: bound}
  - {t_s: 7.5, yaw_rate_dps: 45, ramp_s: 0.2}
  - {t_s: 9.5, yaw_rate_dps: 0, ramp_s: 0.2}   # facing +y: the ramp rises to the right
  - {t_s: 10.0, vx_mps: 1.0, ramp_s: 0.5}
  - {t_s: 13.0, vx_mps: 0.0, ramp_s: 0.5}
  - {t_s: 14.0, gait: pronk}
  - {t_s: 15.0, vx_mps: -0.5, ramp_s: 0.5}     # back across, pronking
  - {t_s: 17.5, vx_mps: 0.0, ramp_s: 0.5}
  - {t_s: 18.5, gait: stand}
expect:
  no_fall: true
  max_abs_roll_deg: 10            # 20 noise seeds: at most 4.0
  max_abs_pitch_deg: 38           # nose up 15 deg with the slope, the bound's swing on top: at most 31.4
  min_y_m: 0.5                    # crossed the ramp (1.2 m at the end)
  min_x_m: 1.2                    # still on the ramp (it starts at x = 1 m; 1.8 m at the end)
  min_z_m: 0.55                   # standing on it, 0.2 m up
