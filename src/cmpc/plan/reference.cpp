#include "cmpc/plan/reference.hpp"

#include <cmath>

namespace cmpc {

Vec3 heading_to_world(const Vec3& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

Vec3 world_to_heading(const Vec3& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec3(c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z());
}

void reference_trajectory(const BodyState& now, const BodyMotionCommand& cmd, int horizon, double dt_s,
                          double gravity_mps2, std::array<StateVec, kMaxHorizon>& x_ref) {
  double yaw = now.rpy_rad.z();
  Vec3 p = now.p_world_m;
  for (int i = 0; i < horizon; ++i) {
    // Integrate position with the mid-step heading (exact for a constant yaw rate to 2nd order).
    const double yaw_mid = yaw + 0.5 * cmd.yaw_rate_radps * dt_s;
    const Vec3 v = heading_to_world(cmd.v_heading_mps, yaw_mid);
    p += v * dt_s;
    yaw += cmd.yaw_rate_radps * dt_s;
    StateVec& x = x_ref[i];
    x.setZero();
    x[kTheta + 1] = cmd.pitch_rad;
    x[kTheta + 2] = yaw;
    x[kPos + 0] = p.x();
    x[kPos + 1] = p.y();
    x[kPos + 2] = cmd.z_world_m;
    x[kOmega + 2] = cmd.yaw_rate_radps;
    const Vec3 v_end = heading_to_world(cmd.v_heading_mps, yaw);
    x[kVel + 0] = v_end.x();
    x[kVel + 1] = v_end.y();
    x[kGravity] = -gravity_mps2;
  }
}

}  // namespace cmpc
