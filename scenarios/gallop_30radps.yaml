name: gallop_30radps
description: "Fast gallop with 30 rad/s legs: 4.0 m/s commanded (the rotary gallop holds 4.5 m/s on 19 of 20 noise seeds and 5 m/s on 1; the transverse one rolled 44 deg at 4.5). The paper reached 6 m/s in its simulation"
robot: cheetah3
duration_s: 14
seed: 1
estimator: kalman
initial: lying
robot_overrides:
  joint_velocity_limit_radps: 30
controller_overrides:                  # the envelope (robots/envelopes/cheetah3.yaml) was measured with the
  transitions.envelope_clamp: false    # robot file's 21 rad/s legs; these are faster
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: gallop}
  - {t_s: 2.5, vx_mps: 4.0, ramp_s: 6.0}
expect:
  no_fall: true
  max_abs_roll_deg: 25
  max_abs_pitch_deg: 25
  windows:
    - {from_s: 12.0, to_s: 14.0, vx_mps: [3.6, 4.4]}
