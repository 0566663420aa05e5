#include "cmpc/plan/footholds.hpp"

namespace cmpc {

Vec3 foothold(const FootholdParams& params, const FootholdInput& in) {
  const Eigen::Vector2d v(in.v_com_world_mps.x(), in.v_com_world_mps.y());
  const Eigen::Vector2d v_cmd(in.v_cmd_world_mps.x(), in.v_cmd_world_mps.y());
  Eigen::Vector2d step = v * (0.5 * in.stance_duration_s);          // eq. (33)
  step += params.velocity_feedback_gain_s * (v - v_cmd);            // velocity-error feedback
  // (v x omega) with omega = [0, 0, w]: (vy w, -vx w).
  const Eigen::Vector2d centripetal(v.y() * in.yaw_rate_cmd_radps, -v.x() * in.yaw_rate_cmd_radps);
  step += params.centripetal_gain * 0.5 * (in.body_height_m / in.gravity_mps2) * centripetal;
  const double norm = step.norm();
  if (norm > params.max_step_from_hip_m) step *= params.max_step_from_hip_m / norm;
  return Vec3(in.p_hip_world_at_touchdown_m.x() + step.x(), in.p_hip_world_at_touchdown_m.y() + step.y(), in.ground_z_m);
}

}  // namespace cmpc
