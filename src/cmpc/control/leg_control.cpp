#include "cmpc/control/leg_control.hpp"

namespace cmpc {

namespace {

// Floor of the operational-space mass of eq. (3)'s gains (a guard near singular leg poses).
constexpr double kMinApparentMass_kg = 1e-3;

}  // namespace

void swing_gains_eq3(const Mat3& Lambda, const SwingGains& gains, Vec3& kp, Vec3& kd) {
  const double w = gains.natural_frequency_radps;
  for (int i = 0; i < 3; ++i) {
    const double apparent_mass_kg = std::max(Lambda(i, i), kMinApparentMass_kg);
    kp[i] = w * w * apparent_mass_kg;
    kd[i] = 2.0 * gains.damping_ratio * w * apparent_mass_kg;
  }
}

Vec3 swing_leg_torque(const LegDynamics& dyn, const Vec3& p_ref, const Vec3& v_ref, const Vec3& a_ref,
                      const SwingGains& gains) {
  Vec3 kp, kd;
  swing_gains_eq3(dyn.Lambda, gains, kp, kd);
  const Vec3 feedback = kp.cwiseProduct(p_ref - dyn.p_foot_body_m) + kd.cwiseProduct(v_ref - dyn.v_foot_body_mps);
  const Vec3 feedforward = dyn.J.transpose() * (dyn.Lambda * (a_ref - dyn.Jdot_qdot)) + dyn.c_Nm + dyn.g_Nm;
  return dyn.J.transpose() * feedback + feedforward;
}

Vec3 stance_leg_torque(const LegDynamics& dyn, const Mat3& R, const Vec3& f_world_N, double damping) {
  const Vec3 force_body = -(R.transpose() * f_world_N) - damping * dyn.v_foot_body_mps;
  return dyn.J.transpose() * force_body;
}

}  // namespace cmpc
