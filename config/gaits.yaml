# Gaits as data (Sec. V). Per gait: the cycle period, the MPC horizon in steps over one cycle
# (the MPC step is period_s / horizon_steps), and per leg [FR, FL, HR, HL] the phase offset of
# touch-down (fraction of the cycle) and the stance fraction. A stance fraction of 0 holds the leg
# up (three_leg), 1 keeps it on the ground (stand). The entry speeds bound the measured speeds
# (heading frame, low-passed) at which the controller switches into the gait: a switch asked at a
# higher speed waits while the velocity command is ramped down (the transition guard,
# src/cmpc/control/transition_guard.hpp; `transitions:` in config/controller.yaml). max_accel_mps2
# limits how fast the velocity command changes while the gait runs (locomotion.max_accel_mps2 when
# that is lower). On felt ground steeper than max_tilt_deg the guard runs another gait.
gaits:
  stand:
    period_s: 0.33
    horizon_steps: 10
    offsets: [0.0, 0.0, 0.0, 0.0]
    stance_fractions: [1.0, 1.0, 1.0, 1.0]
    entry_max_vx_mps: 0.15
    entry_max_vy_mps: 0.15
    entry_max_yaw_rate_dps: 20.0
    max_tilt_deg: 90.0
    max_accel_mps2: 3.0
  trot:                         # diagonal pairs, no flight
    period_s: 0.33
    horizon_steps: 10
    offsets: [0.0, 0.5, 0.5, 0.0]
    stance_fractions: [0.5, 0.5, 0.5, 0.5]
    entry_max_vx_mps: 3.0
    entry_max_vy_mps: 1.5
    entry_max_yaw_rate_dps: 240.0
    max_tilt_deg: 90.0
    max_accel_mps2: 3.0
  flying_trot:                  # diagonal pairs with two short flight phases per cycle
    period_s: 0.3
    horizon_steps: 10
    offsets: [0.0, 0.5, 0.5, 0.0]
    stance_fractions: [0.4, 0.4, 0.4, 0.4]
    entry_max_vx_mps: 3.5
    entry_max_vy_mps: 2.0
    entry_max_yaw_rate_dps: 300.0
    max_tilt_deg: 90.0
    max_accel_mps2: 3.0
  pace:                         # same-side pairs
    period_s: 0.33
    horizon_steps: 10
    offsets: [0.0, 0.5, 0.0, 0.5]
    stance_fractions: [0.5, 0.5, 0.5, 0.5]
    entry_max_vx_mps: 3.0
    entry_max_vy_mps: 1.0
    entry_max_yaw_rate_dps: 240.0
    max_tilt_deg: 90.0
    max_accel_mps2: 3.0
  bound:                        # paper: 90 ms stance, 210 ms swing per foot (3.3 Hz)
    period_s: 0.3
    horizon_steps: 10
    offsets: [0.0, 0.0, 0.5, 0.5]
    stance_fractions: [0.3, 0.3, 0.3, 0.3]
    entry_max_vx_mps: 3.0
    entry_max_vy_mps: 1.0
    entry_max_yaw_rate_dps: 240.0
    max_tilt_deg: 90.0
    max_accel_mps2: 3.0
  pronk:                        # paper: 150 ms on the ground, 350 ms flight
    period_s: 0.5
    horizon_steps: 16
    offsets: [0.0, 0.0, 0.0, 0.0]
    stance_fractions: [0.3, 0.3, 0.3, 0.3]
    entry_max_vx_mps: 1.0
    entry_max_vy_mps: 0.5
    entry_max_yaw_rate_dps: 90.0
    max_tilt_deg: 5.0            # level ground only: on ramps it fell most (docs/reliability.md)
    max_accel_mps2: 3.0
  gallop:                       # rotary sequence FR, FL, HL, HR (round the body; MIT's Cheetah-Software gallop, [0, 0.2, 0.7, 0.9], is transverse: it rolled twice as much)
    period_s: 0.3
    horizon_steps: 10
    offsets: [0.0, 0.2, 0.9, 0.7]
    stance_fractions: [0.4, 0.4, 0.4, 0.4]
    entry_max_vx_mps: 3.5
    entry_max_vy_mps: 1.0
    entry_max_yaw_rate_dps: 180.0
    max_tilt_deg: 90.0
    max_accel_mps2: 3.0
  three_leg:                    # front right held up; the other three step in turn
    period_s: 0.45
    horizon_steps: 15
    offsets: [0.0, 0.0, 0.333, 0.667]
    stance_fractions: [0.0, 0.75, 0.75, 0.75]
    entry_max_vx_mps: 0.2
    entry_max_vy_mps: 0.2
    entry_max_yaw_rate_dps: 20.0
    max_tilt_deg: 5.0            # level ground only, as pronk
    max_accel_mps2: 0.5
