#pragma once
// Joint torques of one leg (Sec. II-D, II-E), from the leg model of src/cmpc/robot/leg_model.hpp.
#include "cmpc/math/types.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {

/// Swing gains: natural frequency and damping ratio of each Cartesian axis.
struct SwingGains {
  double natural_frequency_radps = 50.0;
  double damping_ratio = 0.8;
};

/// Eq. (3): the diagonal Kp with Kp_ii = omega^2 Lambda_ii (and Kd_ii = 2 zeta omega Lambda_ii),
/// so each axis keeps its natural frequency as the leg's apparent mass changes.
void swing_gains_eq3(const Mat3& Lambda, const SwingGains& gains, Vec3& kp_N_per_m, Vec3& kd_Ns_per_m);

/// Eqs. (1)-(2): tau = J^T [Kp (p_ref - p) + Kd (v_ref - v)] + J^T Lambda (a_ref - Jdot qdot) + C qdot + G,
/// all in the body frame (p, v: foot relative to the trunk, from `dyn`).
Vec3 swing_leg_torque(const LegDynamics& dyn, const Vec3& p_ref_body_m, const Vec3& v_ref_body_mps,
                      const Vec3& a_ref_body_mps2, const SwingGains& gains);

/// Eq. (4): the torques that make the foot exert the MPC's ground reaction force. f_world_N is
/// the force ON the robot (the MPC's u); the foot pushes the ground with -f, so
/// tau = J^T R^T (-f). An optional damping of the foot's body-frame velocity is added.
Vec3 stance_leg_torque(const LegDynamics& dyn, const Mat3& R_body_to_world, const Vec3& f_world_N,
                       double damping_Ns_per_m = 0.0);

}  // namespace cmpc
