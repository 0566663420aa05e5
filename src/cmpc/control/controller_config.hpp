#pragma once
// Everything the locomotion controller is tuned with, loaded from config/controller.yaml and
// config/gaits.yaml: ONE set of weights and gains for every gait (the paper's claim).
#include <map>
#include <string>

#include "cmpc/control/swing_trajectory.hpp"
#include "cmpc/estimate/estimator_params.hpp"
#include "cmpc/estimate/ground_plane.hpp"
#include "cmpc/gait/gait_schedule.hpp"
#include "cmpc/mpc/mpc_params.hpp"
#include "cmpc/plan/footholds.hpp"

namespace cmpc {

struct LegControlParams {
  double swing_natural_frequency_hz = 8.0;  ///< eq. (3)
  double swing_damping_ratio = 0.8;
  double stance_damping_Ns_per_m = 0.0;
  double default_swing_height_m = 0.10;
  double late_contact_reach_speed_mps = 0.6;
  double max_late_reach_m = 0.15;
  double touchdown_depth_m = 0.0;  ///< swing feet aim this far below the believed ground
  double swing_apex_phase = 0.5;       ///< fraction of the swing at the apex (swing_trajectory.hpp)
  double swing_xy_start_phase = 0.0;   ///< the x-y motion of a swing starts at this fraction ...
  double swing_xy_end_phase = 1.0;     ///< ... and ends at this one
  double swing_shape_max_xy_speed_mps = 1e9;  ///< the shape gives way to the plain arc above this mean foot speed
  double swing_shape_full_height_m = 0.0;     ///< the shape applies fully from this commanded swing height (none at the default)
};

struct ContactDetectorParams {
  double observer_gain_per_s = 80.0;
  double force_threshold_N = 60.0;
  double min_swing_phase = 0.5;
  double lost_contact_force_ratio = 0.0;  ///< stance: ground force below this fraction of the command ...
  double lost_contact_min_force_N = 100.0;  ///< ... while the command is above this ...
  double lost_contact_time_s = 0.01;      ///< ... for this long: the foot is not on the ground (0 ratio: off)
  double touchdown_band_m = 0.03;         ///< a late foot this close above the believed ground is down
};

struct LocomotionParams {
  double mpc_update_period_s = 0.03;
  double max_accel_mps2 = 3.0;            ///< rate limit of the commanded velocity (plan/command_filter.hpp)
  double max_yaw_accel_radps2 = 12.0;     ///< rate limit of the commanded yaw rate
  double max_position_error_m = 0.1;      ///< the integrated x-y target stays this close to the body
  double max_body_height_rate_mps = 0.2;  ///< rate limit of the commanded body height
  double min_replan_interval_s = 0.005;
  double pitch_follows_slope = 1.0;       ///< 0: level body (the paper); 1: pitch with the felt ground
  double footholds_follow_slope = 1.0;    ///< 0: footholds at the ground under the COM; 1: on the felt plane
  double max_pitch_reference_deg = 30.0;  ///< clamp of the slope-following pitch reference
  /// On a descent steeper than the clamped pitch, lower the COM reference by this fraction of what
  /// keeps the downhill hips at the body height above the felt plane (0: off, 1: all of it).
  double lower_on_descent = 0.0;
};

struct ControllerConfig {
  MpcParams mpc;  ///< horizon and dt_s are replaced per gait
  LegControlParams leg;
  FootholdParams footholds;
  ContactDetectorParams contact;
  LocomotionParams locomotion;
  EstimatorParams estimator;  ///< `estimator:` section (src/cmpc/estimate/estimator_params.hpp)
  GroundPlaneParams ground_plane;  ///< the felt ground (src/cmpc/estimate/ground_plane.hpp)
  GaitTable gaits;
};

/// Loads config_dir/controller.yaml and config_dir/gaits.yaml, then applies `overrides`
/// (dotted keys such as "mpc.alpha" or "leg_control.swing_height_m" -> YAML scalar or flow
/// sequence text). Throws std::invalid_argument naming the file and the field on any problem:
/// unknown key, wrong type, invalid value.
ControllerConfig load_controller_config(const std::string& config_dir,
                                        const std::map<std::string, std::string>& overrides = {});

}  // namespace cmpc
