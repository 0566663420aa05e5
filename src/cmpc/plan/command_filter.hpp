#pragma once
// The operator's command as the planner follows it (Sec. IV-B: the reference comes from the
// commanded velocities and height). Raw commands jump (a key press, a scenario's step change);
// the MPC's reference must stay reachable, so each tick of dt_s:
//   v_x, v_y       <- approach(v, v_cmd, max_accel_mps2 dt)           (heading frame, m/s)
//   yaw rate       <- approach(w, w_cmd, max_yaw_accel_radps2 dt)     (rad/s)
//   body height    <- approach(h, h_cmd, max_body_height_rate_mps dt) (m above the ground)
// with approach(x, t, d) = x + clamp(t - x, -d, d); the gait, the swing height and the stance
// width pass through. Then the filtered velocity is integrated in the world frame into the x-y
// position target the MPC's reference starts from (rather than the measured position, so slow
// drift from model mismatch is corrected by the x-y position weight):
//   p_target <- p_target + R_z(yaw) [v_x, v_y] dt,
// kept within max_position_error_m of the body's x-y position (pulled back along the error).
// Pure functions of (params, state): allocation free, no exceptions.
#include <Eigen/Core>

#include "cmpc/common/operator_command.hpp"
#include "cmpc/common/robot_io.hpp"

namespace cmpc {

struct CommandFilterParams {
  double max_accel_mps2 = 3.0;            ///< rate limit of v_x and v_y
  double max_yaw_accel_radps2 = 12.0;     ///< rate limit of the yaw rate
  double max_body_height_rate_mps = 0.2;  ///< rate limit of the body height
  double max_position_error_m = 0.1;      ///< the x-y target stays this close to the body
};

/// approach(x, t, d) = x + clamp(t - x, -d, d): x moved towards t by at most d (d >= 0).
double approach(double value, double target, double max_step);

/// The filter's state over time.
struct CommandFilterState {
  OperatorCommand command;                                    ///< the rate-limited command
  Eigen::Vector2d p_target_xy_m = Eigen::Vector2d::Zero();  ///< integrated x-y target, world frame
};

/// One tick: rate-limits `raw` into state.command, then integrates state.p_target_xy_m with the
/// filtered velocity at the heading of `body` (header comment).
void filter_command(const CommandFilterParams& params, const OperatorCommand& raw, const BodyState& body,
                    double dt_s, CommandFilterState& state);

}  // namespace cmpc
