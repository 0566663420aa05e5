#pragma once
// Everything the controller is tuned with: ONE set of weights and gains for every gait (the
// paper's claim). Plain structs; config/controller.yaml and config/gaits.yaml hold the values and
// are read by src/cmpc/config/controller_file.hpp (load_controller_config), whose field tables
// give each key's unit, range and meaning. The C++ defaults equal the file's values (a test
// checks it, tests/config/controller_file_test.cpp); the file is the one source.
#include <optional>

#include "cmpc/control/safety.hpp"
#include "cmpc/control/standup.hpp"
#include "cmpc/control/swing_trajectory.hpp"
#include "cmpc/control/envelope.hpp"
#include "cmpc/control/transition_guard.hpp"
#include "cmpc/estimate/estimator_params.hpp"
#include "cmpc/estimate/friction_estimate.hpp"
#include "cmpc/estimate/ground_plane.hpp"
#include "cmpc/gait/gait_schedule.hpp"
#include "cmpc/mpc/mpc_params.hpp"
#include "cmpc/plan/command_filter.hpp"
#include "cmpc/plan/footholds.hpp"

namespace cmpc {

struct LegControlParams {
  double swing_natural_frequency_hz = 10.0;  ///< eq. (3)
  double swing_damping_ratio = 0.8;
  double stance_damping_Ns_per_m = 0.0;
  double default_swing_height_m = 0.10;
  double late_contact_reach_speed_mps = 0.6;
  double max_late_reach_m = 0.15;
  double touchdown_depth_m = 0.02;  ///< swing feet aim this far below the believed ground
  double swing_apex_phase = 0.4;       ///< fraction of the swing at the apex (swing_trajectory.hpp)
  double swing_xy_start_phase = 0.1;   ///< the x-y motion of a swing starts at this fraction ...
  double swing_xy_end_phase = 0.9;     ///< ... and ends at this one
  double swing_shape_max_xy_speed_mps = 4.0;  ///< the shape gives way to the plain arc above this mean foot speed
  double swing_shape_full_height_m = 0.20;    ///< the shape applies fully from this commanded swing height (none at the default)
};

struct ContactDetectorParams {
  double observer_gain_per_s = 80.0;
  double force_threshold_N = 60.0;
  double min_swing_phase = 0.5;
  double lost_contact_force_ratio = 0.25;  ///< stance: ground force below this fraction of the command ...
  double lost_contact_min_force_N = 100.0;  ///< ... while the command is above this ...
  double lost_contact_time_s = 0.01;      ///< ... for this long: the foot is not on the ground (0 ratio: off)
  double touchdown_band_m = 0.03;         ///< a late foot this close above the believed ground is down
  /// The observer's gravity: 0, the nominal g (trunk held still; in flight it reads the leg's
  /// weight as ground force); > 0, minus the accelerometer's specific force low-passed with this
  /// time constant (about 0 in flight).
  double observer_gravity_filter_s = 0.0;
};

struct LocomotionParams {
  double mpc_update_period_s = 0.02;
  CommandFilterParams command_filter;     ///< rate limits and the x-y target (plan/command_filter.hpp), same section
  double min_replan_interval_s = 0.005;
  double pitch_follows_slope = 1.0;       ///< 0: level body (the paper); 1: pitch with the felt ground
  double footholds_follow_slope = 1.0;    ///< 0: footholds at the ground under the COM; 1: on the felt plane
  double max_pitch_reference_deg = 20.0;  ///< clamp of the slope-following pitch reference
  /// On a descent steeper than the clamped pitch, lower the COM reference by this fraction of what
  /// keeps the downhill hips at the body height above the felt plane (0: off, 1: all of it).
  double lower_on_descent = 1.0;
  /// config/gaits.yaml's periods are for this nominal body height (Cheetah 3's); other robots run
  /// them Froude-scaled (scale_gait_timing, control/gait_scaling.hpp).
  double gait_reference_body_height_m = 0.45;
};

/// The MPC's single rigid body as configured (`mpc.mass_kg`, `mpc.inertia_body_kgm2`,
/// `mpc.com_body_m`, `mpc.f_max_N`), all optional: config/controller.yaml sets none of them, a
/// robot file's `controller:` section or a scenario's overrides may. An unset value is the robot's
/// own (resolve_mpc_model, src/cmpc/control/mpc_model.hpp). Cheetah 3's file sets Table I's.
struct MpcModelSettings {
  std::optional<double> mass_kg;
  std::optional<Vec3> inertia_body_kgm2;  ///< diagonal [Ixx, Iyy, Izz] about the COM, body axes
  std::optional<Vec3> com_body_m;         ///< the COM from the trunk's body origin, body frame
  std::optional<double> f_max_N;          ///< eq. (22)'s upper bound
};

/// The `safety:` section: the guard's tuning (SafetyParams) and how the factory sets it up.
struct SafetySettings {
  bool enabled = true;              ///< wrap the controller in the SafetyGuard
  double mpc_time_budget_us = 0.0;  ///< MpcSupervisor::set_time_budget_us (0: overruns only counted)
  SafetyParams guard;
};

/// The `faults:` section: injected faults for tests and demonstrations
/// (MpcSupervisor::inject_infeasible_qps).
struct FaultInjection {
  long infeasible_qp_first_update = 0;  ///< from this MPC update on (0-based) ...
  long infeasible_qp_updates = 0;       ///< ... this many get an infeasible QP (0: none)
};

struct ControllerConfig {
  MpcParams mpc;  ///< horizon and dt_s are replaced per gait; body and f_max_N resolved from mpc_model
  MpcModelSettings mpc_model;          ///< as configured (unset: the robot's own)
  Vec3 mpc_com_body_m = Vec3::Zero();  ///< resolved: the lever arms r_i start here (PlanState::com_offset_world_m)
  LegControlParams leg;
  FootholdParams footholds;
  ContactDetectorParams contact;
  LocomotionParams locomotion;
  EstimatorParams estimator;  ///< `estimator:` section (src/cmpc/estimate/estimator_params.hpp)
  GroundPlaneParams ground_plane;  ///< `ground_plane:` the felt ground (src/cmpc/estimate/ground_plane.hpp)
  FrictionEstimateParams friction;  ///< `friction:` the felt friction, the MPC's mu (src/cmpc/estimate/friction_estimate.hpp)
  StandupParams standup;      ///< `standup:` (the start-up controller, standup.hpp)
  SafetySettings safety;      ///< `safety:`
  TransitionParams transitions;  ///< `transitions:` the transition guard (control/transition_guard.hpp)
  FaultInjection faults;      ///< `faults:`
  GaitTable gaits;            ///< config/gaits.yaml
  Envelope envelope;          ///< the robot's operating envelope (its file's `envelope:`; absent: empty)
};

/// The MPC's horizon for a gait: mpc.horizon_steps when set (> 0), else the gait's own
/// horizon_steps (one cycle). The step stays the gait's, gait.mpc_dt_s().
inline int mpc_horizon_steps(const MpcParams& mpc, const GaitParams& gait) {
  return mpc.horizon_override_steps > 0 ? mpc.horizon_override_steps : gait.horizon_steps;
}

}  // namespace cmpc
