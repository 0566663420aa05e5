#include "cmpc/mpc/srbd_model.hpp"

#include "cmpc/math/rotation.hpp"

namespace cmpc {

StateMat srbd_A_continuous(double yaw_rad) {
  StateMat a = StateMat::Zero();
  a.block<3, 3>(kTheta, kOmega) = omega_world_to_euler_rate_approx(yaw_rad);  // eq. (12)
  a.block<3, 3>(kPos, kVel) = Mat3::Identity();
  a(kVel + 2, kGravity) = 1.0;
  return a;
}

InputMat srbd_B_continuous(const SrbdBody& body, double yaw_rad, const std::array<Vec3, kNumLegs>& r_world_m) {
  InputMat b = InputMat::Zero();
  const Mat3 inertia_inv = inertia_world_approx(yaw_rad, body.inertia_body_kgm2).inverse();  // eq. (15)
  const double inv_mass = 1.0 / body.mass_kg;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    b.block<3, 3>(kOmega, 3 * leg) = inertia_inv * skew(r_world_m[leg]);
    b.block<3, 3>(kVel, 3 * leg) = inv_mass * Mat3::Identity();
  }
  return b;
}

}  // namespace cmpc
