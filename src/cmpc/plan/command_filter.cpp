#include "cmpc/plan/command_filter.hpp"

#include <algorithm>

#include "cmpc/plan/reference.hpp"

namespace cmpc {

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

void filter_command(const CommandFilterParams& params, const OperatorCommand& raw, const BodyState& body,
                    double dt_s, CommandFilterState& state) {
  OperatorCommand& c = state.command;
  const double dv = params.max_accel_mps2 * dt_s;
  c.vx_mps = approach(c.vx_mps, raw.vx_mps, dv);
  c.vy_mps = approach(c.vy_mps, raw.vy_mps, dv);
  c.yaw_rate_radps = approach(c.yaw_rate_radps, raw.yaw_rate_radps, params.max_yaw_accel_radps2 * dt_s);
  c.body_height_m = approach(c.body_height_m, raw.body_height_m, params.max_body_height_rate_mps * dt_s);
  c.swing_height_m = raw.swing_height_m;
  c.stance_width_m = raw.stance_width_m;
  c.gait = raw.gait;
  const Vec3 v = heading_to_world(Vec3(c.vx_mps, c.vy_mps, 0.0), body.rpy_rad.z());
  state.p_target_xy_m += v.head<2>() * dt_s;
  const Eigen::Vector2d err = state.p_target_xy_m - body.p_world_m.head<2>();
  const double limit = params.max_position_error_m;
  if (err.norm() > limit) state.p_target_xy_m = body.p_world_m.head<2>() + err * (limit / err.norm());
}

}  // namespace cmpc
