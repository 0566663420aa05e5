#pragma once
// Proprioceptive contact detection for one leg: a generalized-momentum observer (De Luca's
// residual) estimates the external joint torque tau_ext from the commanded torques and the leg
// model alone (no force sensor, no simulator contact list):
//   p = M(q) dq,   r = K (p - p0 - integral(tau - C dq - g + Mdot dq + r) dt)   ->  tau_ext,
// using Mdot dq = C dq + C^T dq. The ground force on the foot is F = J^-T tau_ext (body frame);
// contact is its upward world component above a threshold. The trunk is treated as fixed, so
// trunk accelerations appear as noise the threshold must exceed; g is the leg's gravity torque
// for the gravity the caller gives: the nominal one (dyn.g_Nm: a trunk held still, so that in
// flight, when trunk and leg fall together, the observer reads the leg's weight as ground force),
// or minus the trunk's measured specific force (about 0 in flight; gravity_torques_Nm).
#include "cmpc/math/types.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {

struct ContactObserverParams {
  double gain_per_s = 80.0;
  double force_threshold_N = 60.0;
};

class ContactObserver {
 public:
  ContactObserver() = default;
  explicit ContactObserver(const ContactObserverParams& params) : params_(params) {}
  /// Restart the observer at the current momentum (e.g. at lift-off).
  void reset(const LegDynamics& dyn, const Vec3& dq_radps);
  /// One tick: `tau_applied_Nm` are the torques of the previous tick, `dyn` and dq the current
  /// leg state. Returns the estimated ground force on the foot, world frame.
  Vec3 update(const LegDynamics& dyn, const Vec3& dq_radps, const Vec3& tau_applied_Nm, const Mat3& R_body_to_world,
              double dt_s) {
    return update(dyn, dyn.g_Nm, dq_radps, tau_applied_Nm, R_body_to_world, dt_s);
  }
  /// The same with the leg's gravity torque `g_Nm` given (see above).
  Vec3 update(const LegDynamics& dyn, const Vec3& g_Nm, const Vec3& dq_radps, const Vec3& tau_applied_Nm,
              const Mat3& R_body_to_world, double dt_s);
  /// Upward ground force above the threshold.
  bool in_contact() const { return force_world_N_.z() > params_.force_threshold_N; }
  const Vec3& force_world_N() const { return force_world_N_; }
  const Vec3& residual_Nm() const { return residual_; }

 private:
  ContactObserverParams params_;
  Vec3 integral_ = Vec3::Zero();
  Vec3 p0_ = Vec3::Zero();
  Vec3 residual_ = Vec3::Zero();
  Mat3 M_prev_ = Mat3::Zero();
  bool initialised_ = false;
  Vec3 force_world_N_ = Vec3::Zero();
};

}  // namespace cmpc
