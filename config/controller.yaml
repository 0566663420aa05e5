# Controller parameters: ONE set for every gait (the paper's claim, Sec. V). Units in the names.
# Every key is required: this file is the one source of the values (the C++ structs' defaults are
# the same numbers, tests/config/controller_file_test.cpp checks it). Each key's unit, range and
# meaning are in the field tables of src/cmpc/config/controller_file.cpp.
# Scenario files may override any key under controller_overrides (dotted path, e.g. mpc.alpha).
mpc:
  # The MPC's single rigid body (mass_kg, inertia_body_kgm2, com_body_m) and f_max_N are the
  # robot's own: the whole multibody model at its nominal stance and the force its legs hold there
  # (src/cmpc/control/mpc_model.hpp). A robot file's `controller:` section may set them
  # (robots/cheetah3.yaml keeps Table I's), a scenario's controller_overrides too.
  gravity_mps2: 9.8                         # |g_z|
  mu: 0.6                                   # friction coefficient of the square pyramid (eqs. 23-24)
  f_min_N: 10.0                             # least normal force of a stance foot (eq. 22)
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
  horizon_steps: 0                          # K > 0: K steps for every gait at its own step length (a longer look-ahead); 0: each gait's own
  solver: least_distance                    # the QP solver: least_distance, active_set or ipm
  structure: auto                           # the QP's form: condensed, stagewise or auto (stage-wise from 25 force variables on)
  qp_max_iterations: 500
  warm_start: true                          # seed each QP with the previous active set, shifted

# Swing and stance leg control (Sec. II-D, II-E).
leg_control:
  swing_natural_frequency_hz: 10.0  # omega of eq. (3): Kp_ii = omega^2 Lambda_ii
  swing_damping_ratio: 0.8          # Kd_ii = 2 zeta omega Lambda_ii (same scaling, for damping)
  stance_damping_Ns_per_m: 0.0      # optional foot-velocity damping in stance (paper: none)
  default_swing_height_m: 0.10
  late_contact_reach_speed_mps: 0.6 # a foot not down at its touch-down time keeps reaching down
  max_late_reach_m: 0.15            # a late foot is declared down after reaching this far
  touchdown_depth_m: 0.02           # swing feet aim this far below the believed ground (firm touch-down)
  swing_apex_phase: 0.4             # fraction of the swing at which the foot reaches its apex (0.5: the symmetric arc; earlier lifts a foot clear of a riser before it moves on)
  swing_xy_start_phase: 0.1         # the foot's x-y motion runs from this fraction of the swing ...
  swing_xy_end_phase: 0.9           # ... to this one: it lifts first and comes down from above its foothold
  swing_shape_max_xy_speed_mps: 4.0 # a long fast step blends back to the plain arc to keep the foot's mean x-y speed under this (joint speed limits)
  swing_shape_full_height_m: 0.20   # the shape (above) is for stepping over things: none at default_swing_height_m, all of it from this commanded swing height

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
  lost_contact_force_ratio: 0.25    # a stance foot whose estimated ground force stays below this fraction of the commanded one ...
  lost_contact_min_force_N: 100.0   # ... while at least this much is commanded ...
  lost_contact_time_s: 0.01         # ... for this long pushes on nothing: it is not on the ground (back to swing / reaching down)
  touchdown_band_m: 0.03            # a late foot (reaching down after its touch-down time) this close above the believed ground is declared down
  # The observer's gravity. 0: the nominal g, the trunk held still (in flight, when trunk and legs
  # fall together, it reads each leg's weight as ground force: Cheetah 3 about 51 N, Go2 22.5 N,
  # Mini Cheetah 13.8 N). > 0: minus the accelerometer's specific force, low-passed with this time
  # constant (about 0 in flight). Go2 uses 0.005 (robots/go2.yaml); with 0.005 here Cheetah 3's
  # suite passed 35 of 36 (three_leg's mean vx 0.5516 against <= 0.55; 0.547 with 0).
  observer_gravity_filter_s: 0.0

# Locomotion loop.
locomotion:
  mpc_update_period_s: 0.02         # MPC rate (25-50 Hz); the horizon step comes from the gait
  max_accel_mps2: 3.0               # command rate limit, forward and lateral
  max_yaw_accel_radps2: 12.0
  max_body_height_rate_mps: 0.2     # command rate limit of the body height
  max_position_error_m: 0.10        # the x-y reference starts at most this far from the body
  min_replan_interval_s: 0.005       # re-plan at once on a touch-down or lift-off, at most this often
  pitch_follows_slope: 1.0          # 0: level body (paper); 1: pitch with the ground the feet feel
  footholds_follow_slope: 1.0       # 0: footholds at the ground height under the COM; 1: on the felt plane
  max_pitch_reference_deg: 20.0     # clamp of the slope-following pitch reference (stairs feel like 30 deg: 25 let the trunk overshoot to ~40 deg)
  lower_on_descent: 1.0             # descending more steeply than that, lower the COM so the downhill hips keep the body height above the felt plane (0: off)
  gait_reference_body_height_m: 0.45  # config/gaits.yaml's periods are Cheetah 3's (0.45 m); a robot of nominal height h runs them x sqrt(h / 0.45)

# The ground the feet feel (src/cmpc/estimate/ground_plane.hpp): a line through the stance feet
# along the heading, or, on tilted ground, the plane the stance feet's height differences measure;
# low-passed; blind (joint encoders and the IMU only).
ground_plane:
  filter_time_s: 0.1                # low-pass time constant of the ground height and slope
  max_slope: 0.7                    # clamp of the estimated |dz/dx| (35 deg)
  min_fore_aft_variance_m2: 0.01    # the stance feet must be spread this much fore-aft (variance, ~0.2 m apart) to measure the slope
  tilt_enter_deg: 5.0               # above this tilt the stance plane is used (turning with the body, across it too; the friction pyramid leans with it)
  tilt_leave_deg: 3.5               # ... below this the stance line again (level ground: the line, as tuned)
  max_tilt_deg: 18.0                # steeper is taken for stairs (level treads, where the line was tuned): the line
  bearing_after_s: 0.03             # the stance plane reads a foot this long after its touch-down, while its force observer feels the ground
  bearing_max_speed_mps: 0.3        # ... and while it moves slower than this (not sliding, not swinging)

# The friction the feet feel (src/cmpc/estimate/friction_estimate.hpp): a stance foot that slides
# (after settle_s, faster than slip_speed_mps for slip_time_s, while carrying min_load_fraction of
# the weight) lowers the MPC's mu so that the pyramid's bound in the direction it
# pushed is margin x the force ratio that slipped; without slips mu climbs back to mpc.mu.
friction:
  enabled: true
  min_mu: 0.3                       # floor of the estimate; a slip that implies less is not friction (a foot off a step's edge) and is ignored
  slip_speed_mps: 0.3               # a stance foot this fast (horizontal) is sliding (the estimator's own slip test uses 0.3)
  slip_time_s: 0.01                 # ... for 10 ms in a row
  min_load_fraction: 0.1            # judged only while the MPC has the foot carry a tenth of the weight or more (a barely loaded foot drags)
  settle_s: 0.03                    # not in the first 30 ms after touch-down (the foot is still stopping) nor the last 30 ms before lift-off (it unloads and drags)
  margin: 0.7                       # after a slip the pyramid holds 70% of the ratio that slipped, in the direction the foot pushed (0.8 and 0.9 left 3 and more of the Mini Cheetah sweep's 200 runs falling, 0.7 two)
  max_step: 0.15                    # one slip lowers the estimate by at most 15% (a misjudged slip costs little; on a slippery floor they come one after another)
  recovery_per_s: 0.05              # back from 0.4 to 0.6 in 4 s without a slip

# Proprioceptive state estimator (`estimator: kalman`; src/cmpc/estimate/*.hpp give the
# equations). Sensor figures are robots/cheetah3.yaml's `sensors:` section; the rest was tuned on
# trot_forward / trot_turn / trot_kick with sensor noise on.
estimator:
  orientation:
    correction_gain_per_s: 20.0     # IMU quaternion (0.001 rad white noise) low-passed at ~3 Hz; gyro fills in
    bias_gain_per_s2: 5.0           # gyro bias (0.002 rad/s) learnt with a ~4 s time constant
    max_gyro_bias_radps: 0.05       # a bias larger than this is a broken sensor, not a bias
  kalman:
    # process noise densities (variance per tick = value^2 * dt)
    accel_noise_mps2_per_sqrt_hz: 0.02       # 0.05 m/s^2 white per 1 kHz sample = 0.0016/sqrt(Hz), x12 for the 0.04 m/s^2 bias and vibration
    position_noise_m_per_sqrt_hz: 0.002      # integration/timing error of p; small
    foot_noise_m_per_sqrt_hz: 0.01           # stance foot creep: soft contact and slip (~1 mm over a stance)
    untrusted_foot_noise_m_per_sqrt_hz: 10.0 # a swing foot moves freely (re-anchored by its kinematics)
    # measurement noise, one sample
    kinematic_position_noise_m: 0.002        # encoders 0.0002 rad x 0.7 m leg = 0.14 mm; contact penetration and foot rolling dominate
    kinematic_velocity_noise_mps: 0.05       # encoder velocity 0.02 rad/s x 0.7 m = 0.014 m/s per joint, x3 for impacts and creep (0.05-0.1 tried: 0.1 misses the trot_kick roll limit)
    untrusted_variance_scale: 1.0e6          # variance multiplier of a foot with trust 0
    touchdown_ramp_s: 0.02                   # trust ramps in after touch-down (impact, bounce)
    vertical_settle_s: 0.10                  # z trust ramps in slower: the foot sinks ~1 cm into the soft ground at impact and rises back over ~100 ms
    liftoff_ramp_s: 0.02                     # and out before lift-off (the foot unloads, may slide)
    foothold_height_noise_m: 0.01            # prior, per sample: a settled foot is where the ground is predicted (level with its previous foothold, or on the plane of the footholds; state_estimator.hpp): stops the ~1 cm/step settling drift
    foothold_step_gate_m: 0.03               # ... unless it landed this far off the prediction (a stair, debris): larger than the settling, smaller than a step (0.02 lets gallop drift, 0.04 mistakes the first step onto a ramp for level)
    foothold_plane_tolerance_m: 0.005        # the footholds are on a plane (a ramp) when all four are within this of their best-fit plane; the plane is used where it is this far off level
    slip_velocity_mps: 0.3                   # a stance leg implying a velocity this far off the estimate is slipping or airborne: ignored that tick
    initial_position_sigma_m: 0.01
    initial_velocity_sigma_mps: 0.1
    dropped_input_accel_sigma_mps2: 5.0      # a lost accelerometer sample: constant velocity, this uncertain

# The start-up controller (src/cmpc/control/standup.hpp): from lying to the nominal stance.
standup:
  duration_s: 1.5                   # rise time
  kp_Nm_per_rad: 400.0              # joint stiffness
  kd_Nms_per_rad: 12.0              # joint damping
  weight_feedforward: true          # carry a quarter of the weight per leg (J^T m g / 4), ramped in

# The safety guard around the controller (src/cmpc/control/safety.hpp).
safety:
  enabled: true                     # wrap the controller in the guard
  mpc_time_budget_us: 0.0           # an MPC update slower than this is an overrun and an MPC fault (0: overruns of the update period are only counted)
  fault_persist_ticks: 50           # consecutive ticks with a rejected reading (50 ms) before the safe damping mode
  mpc_fault_persist_updates: 5      # failed or overrun MPC updates in a row before the safe damping mode
  joint_range_margin_rad: 0.3       # joint readings this far past the joint range are rejected
  max_joint_speed_radps: 105.0      # faster joint-velocity readings are rejected (5x the limit)
  max_gyro_radps: 35.0              # a typical IMU's range (2000 deg/s)
  max_accel_mps2: 160.0             # 16 g
  damping_Nms_per_rad: 4.0          # kd of the safe damping mode

# The transition guard (src/cmpc/control/transition_guard.hpp): a command the running gait cannot
# take safely is shaped. Stand with a velocity command steps in stepping_gait; a switch into a gait
# waits until the measured speeds are within that gait's entry speeds (config/gaits.yaml), the
# velocity command ramped towards them meanwhile; a standing robot whose capture point leaves its
# support polygon steps; stand returns when the command is zero and the body still.
transitions:
  stepping_gait: trot               # a standing robot steps in this gait (a velocity command in stand, a push)
  command_deadband_mps: 0.05        # forward and sideways commands up to this count as zero
  command_deadband_dps: 3.0         # yaw rate commands up to this count as zero
  decel_mps2: 1.5                   # a deferred switch ramps the velocity command towards the new gait's entry speeds this fast ...
  yaw_decel_dps2: 180.0             # ... and the yaw rate command this fast ...
  entry_margin: 0.8                 # ... towards this fraction of them (so the measured speed gets inside)
  speed_filter_time_s: 0.1          # the measured speeds the entry rules compare are low-passed (trot sways within a cycle)
  settle_time_s: 0.5                # stand is entered after the speeds have been within its entry speeds this long
  push_recovery: true               # a standing robot whose capture point leaves the support polygon steps
  capture_margin_m: 0.05            # ... the polygon of the four feet shrunk by this
  envelope_clamp: true              # commands stay inside the robot's measured envelope (robots/envelopes/); off to measure one
  envelope_follows_friction: true   # its speed limits shrink with the felt friction ...
  envelope_full_speed_mu: 0.58      # ... below this felt mu: x min(1, mu_felt / 0.58) (docs/configuration.md: the trade-off measured)

# Injected faults, for tests and demonstrations (LocomotionController::inject_infeasible_qps).
faults:
  infeasible_qp_first_update: 0     # from this MPC update on (0-based) ...
  infeasible_qp_updates: 0          # ... this many updates get an infeasible QP (0: none)
