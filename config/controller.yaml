# Controller parameters: ONE set for every gait (the paper's claim, Sec. V). Units in the names.
# Scenario files may override any key under controller_overrides (dotted path, e.g. mpc.alpha).
mpc:
  # Table I of the paper: the MPC's simplified single-rigid-body model.
  mass_kg: 43.0
  inertia_body_kgm2: [0.41, 2.1, 2.1]     # Ixx, Iyy, Izz about the COM, body frame
  gravity_mps2: 9.8                         # |g_z|
  mu: 0.6                                   # friction coefficient of the square pyramid (eqs. 23-24)
  f_min_N: 10.0                             # normal force bounds of a stance foot (eq. 22)
  f_max_N: 666.0
  alpha: 1.0e-6                             # force weight, K = alpha * I (eq. 28)
  # Diagonal state weights L (eq. 28), state order [Theta, p, omega, v] (the gravity state is
  # not weighted). Table I gives Theta 1, z 50, yaw rate 1, v 1; the paper leaves x, y and the
  # roll/pitch rates unspecified: x-y position is weighted lightly so drift is corrected without
  # fighting the velocity command.
  weights:
    theta: [1.0, 1.0, 1.0]
    p: [2.0, 2.0, 50.0]
    omega: [0.0, 0.0, 1.0]
    v: [1.0, 1.0, 1.0]
  # The horizon (steps) and step length come from each gait: one gait cycle (config/gaits.yaml).
  qp_max_iterations: 500

# Swing and stance leg control (Sec. II-D, II-E).
leg_control:
  swing_natural_frequency_hz: 10.0  # omega of eq. (3): Kp_ii = omega^2 Lambda_ii
  swing_damping_ratio: 0.8          # Kd_ii = 2 zeta omega Lambda_ii (same scaling, for damping)
  stance_damping_Ns_per_m: 0.0      # optional foot-velocity damping in stance (paper: none)
  default_swing_height_m: 0.10
  late_contact_reach_speed_mps: 0.6 # a foot not down at its touch-down time keeps reaching down
  max_late_reach_m: 0.15            # a late foot is declared down after reaching this far
  touchdown_depth_m: 0.02           # swing feet aim this far below the believed ground (firm touch-down)

# Footholds (eq. 33 and the documented extra terms in src/cmpc/plan/footholds.hpp).
footholds:
  velocity_feedback_gain_s: 0.10
  centripetal_gain: 1.0
  max_step_from_hip_m: 0.30
  max_rise_above_feet_m: 0.0        # footholds no higher than the highest stance foot + this (blind stairs)

# Proprioceptive contact detection (src/cmpc/estimate/contact_detector.hpp).
contact:
  observer_gain_per_s: 80.0         # generalized-momentum observer bandwidth
  force_threshold_N: 60.0           # estimated vertical ground force that means contact
  min_swing_phase: 0.5              # no early touch-down before this fraction of the swing

# Locomotion loop.
locomotion:
  mpc_update_period_s: 0.02         # MPC rate (25-50 Hz); the horizon step comes from the gait
  max_accel_mps2: 3.0               # command rate limit, forward and lateral
  max_yaw_accel_radps2: 12.0
  max_position_error_m: 0.10        # the x-y reference starts at most this far from the body
  min_replan_interval_s: 0.005       # re-plan at once on a touch-down or lift-off, at most this often
  pitch_follows_slope: 1.0          # 0: level body (paper); 1: pitch with the ground the feet feel
  footholds_follow_slope: 1.0       # 0: footholds at the ground height under the COM; 1: on the felt plane
  max_pitch_reference_deg: 25.0     # clamp of the slope-following pitch reference
