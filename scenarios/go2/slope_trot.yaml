# Go2 walks the slope 3.7 cm below its nominal 0.33 m (the lowest trot height of its envelope).
# Its knee cannot straighten past 48 deg (0.838 rad), so at 0.33 m a leg reaches only 6 cm
# further down (Cheetah 3: 24 cm at 0.45 m, Mini Cheetah 11 at 0.29); going down the ramp a front
# foot then lands late, the pair believed down is in the air and the trunk pitches nose-down and
# rolls over past the plateau's edge: 0 of 20 noise seeds held (ground truth falls too). At
# 0.293 m, 9.6 cm of reach: 19 of 20 (0.30 m: 17 of 20). A Go2 operator lowers the body on
# rough ground the same way.
name: go2_slope_trot
description: "Go2: trotting up and down a 15 deg slope at 0.5 m/s, blind"
robot: go2
duration_s: 18
seed: 1
estimator: kalman
initial: lying
terrain:
  friction: 0.8
  features:
    - {type: slope, angle_deg: 15, start_x_m: 1.0, length_m: 2.0}
    - {type: slope, angle_deg: -15, start_x_m: 3.5, length_m: 2.0}
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 2.5, vx_mps: 0.5, ramp_s: 1.0, body_height_m: 0.293}
expect:
  no_fall: true
  max_abs_roll_deg: 20
  max_abs_pitch_deg: 25
  min_x_m: 5.7
