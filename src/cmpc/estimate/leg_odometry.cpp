#include "cmpc/estimate/leg_odometry.hpp"

#include "cmpc/math/rotation.hpp"

namespace cmpc {

void LegOdometry::reset(const Vec3& p_world_m) {
  state_ = BodyState{};
  state_.p_world_m = p_world_m;
}

const BodyState& LegOdometry::update(const SensorReadings& s, const std::array<LegDynamics, kNumLegs>& dyn,
                                     const std::array<bool, kNumLegs>& contact, double dt) {
  if (s.imu_valid && s.imu_quat_body_to_world.coeffs().allFinite() && s.gyro_body_radps.allFinite()) {
    state_.R_body_to_world = s.imu_quat_body_to_world.normalized().toRotationMatrix();
    state_.rpy_rad = rpy_from_rotation(state_.R_body_to_world);
    state_.omega_world_radps = state_.R_body_to_world * s.gyro_body_radps;
    if (s.accel_body_mps2.allFinite())
      state_.v_world_mps += (state_.R_body_to_world * s.accel_body_mps2 - Vec3(0, 0, params_.gravity_mps2)) * dt;
  }
  Vec3 v_sum = Vec3::Zero();
  Vec3 z_sum = Vec3::Zero();
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    const Vec3 p_rel = state_.R_body_to_world * dyn[leg].p_foot_body_m;
    v_sum += -(state_.R_body_to_world * dyn[leg].v_foot_body_mps + state_.omega_world_radps.cross(p_rel));
    z_sum.z() += -p_rel.z();
    ++n;
  }
  if (n > 0 && v_sum.allFinite()) {
    const double w = params_.velocity_blend;
    state_.v_world_mps = (1.0 - w) * state_.v_world_mps + w * (v_sum / n);
  }
  state_.p_world_m += state_.v_world_mps * dt;
  if (n > 0) state_.p_world_m.z() = 0.9 * state_.p_world_m.z() + 0.1 * (z_sum.z() / n);
  return state_;
}

}  // namespace cmpc
