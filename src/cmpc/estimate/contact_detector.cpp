#include "cmpc/estimate/contact_detector.hpp"

#include <Eigen/LU>

namespace cmpc {

void ContactObserver::reset(const LegDynamics& dyn, const Vec3& dq) {
  p0_ = dyn.M * dq;
  integral_.setZero();
  residual_.setZero();
  M_prev_ = dyn.M;
  force_world_N_.setZero();
  initialised_ = true;
}

Vec3 ContactObserver::update(const LegDynamics& dyn, const Vec3& g_Nm, const Vec3& dq, const Vec3& tau, const Mat3& R,
                             double dt) {
  if (!initialised_ || !dq.allFinite()) {
    reset(dyn, dq.allFinite() ? dq : Vec3::Zero());
    return force_world_N_;
  }
  const Vec3 mdot_dq = (dyn.M - M_prev_) * dq / dt;
  M_prev_ = dyn.M;
  integral_ += (tau - dyn.c_Nm - g_Nm + mdot_dq + residual_) * dt;
  residual_ = params_.gain_per_s * (dyn.M * dq - p0_ - integral_);
  // tau_ext = J^T F  ->  F = J^-T tau_ext (body frame), the ground's force on the foot.
  const Eigen::FullPivLU<Mat3> lu(dyn.J.transpose());
  const Vec3 f_body = lu.isInvertible() ? Vec3(lu.solve(residual_)) : Vec3::Zero();
  force_world_N_ = R * f_body;
  return force_world_N_;
}

}  // namespace cmpc
