#pragma once
// Leg kinematics and dynamics of one leg seen as a 3-DoF chain on a FIXED trunk, in the body
// frame: what the paper's leg controller needs (Sec. II, eqs. 1-4). Joint conventions and frames:
// robot_model.hpp. Free functions over (model, leg, q, dq); no allocation, no MuJoCo.
#include "cmpc/math/types.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// Foot-centre position relative to the body origin (the trunk COM for Cheetah 3), body frame (the paper's B_P_i in eq. 1).
/// \param leg 0 FR, 1 FL, 2 HR, 3 HL.  \param q_rad [ab/ad, hip, knee].
Vec3 foot_position_body(const RobotModel& model, int leg, const Vec3& q_rad);

/// Foot Jacobian J_i (eq. 1, 2, 4): v_foot_body = J dq, body frame, trunk fixed. Column k is
/// axis_k x (p_foot - p_joint_k).
Mat3 foot_jacobian_body(const RobotModel& model, int leg, const Vec3& q_rad);

/// The shank's angular velocity (body frame): the trunk's plus ab/ad about body x plus hip and
/// knee about the ab/ad-rotated -y axis. The foot sphere turns with it, so its ground contact point
/// moves at the foot centre's velocity minus omega_shank x (foot_radius e_z) (world frame).
Vec3 shank_angular_velocity_body(const Vec3& omega_trunk_body_radps, const Vec3& q_rad, const Vec3& dq_radps);

/// Everything eqs. (1)-(3) need for one leg, body frame, trunk fixed.
struct LegDynamics {
  Vec3 p_foot_body_m = Vec3::Zero();    ///< foot centre
  Vec3 v_foot_body_mps = Vec3::Zero();  ///< J dq
  Mat3 J = Mat3::Zero();                ///< foot Jacobian
  Vec3 Jdot_qdot = Vec3::Zero();        ///< dJ/dt dq: foot acceleration at ddq = 0 (eq. 2)
  Mat3 M = Mat3::Zero();                ///< joint-space mass matrix, armature included
  Vec3 c_Nm = Vec3::Zero();             ///< C(q, dq) dq: Coriolis and centrifugal torques (eq. 2)
  Vec3 g_Nm = Vec3::Zero();             ///< G(q): torques that hold the leg against gravity (eq. 2)
  Mat3 Lambda = Mat3::Zero();           ///< operational-space inertia (J M^-1 J^T)^-1 (eqs. 2, 3)
};

/// Fills `out` for one leg at (q, dq) with gravity `gravity_body_mps2` (body frame; e.g.
/// R^T [0 0 -9.81] for the current orientation). Recursive Newton-Euler on the 3-link chain
/// (links and rotors from model.link_inertial, armature on the diagonal of M), so that
/// M ddq + c + g = tau (MuJoCo's qfrc_bias = c + g). Near a singular leg (straight knee) Lambda
/// is regularised: eigenvalues of J M^-1 J^T are floored at 1e-3 kg^-1 (apparent mass <= 1000 kg).
void compute_leg_dynamics(const RobotModel& model, int leg, const Vec3& q_rad, const Vec3& dq_radps,
                          const Vec3& gravity_body_mps2, LegDynamics& out);

/// G(q) alone for the gravity `gravity_body_mps2` (body frame): what compute_leg_dynamics puts in
/// g_Nm for the same gravity (linear in it). The contact observer's gravity when the trunk is not
/// held still: minus the trunk's specific force (what an accelerometer reads), about 0 in flight.
Vec3 gravity_torques_Nm(const RobotModel& model, int leg, const Vec3& q_rad, const Vec3& gravity_body_mps2);

/// Analytic inverse kinematics, knee-backward branch (knee angle >= 0, the nominal stance's; the foot offset included):
/// joint angles that put the foot centre at p_foot_body_m (body frame). Returns false when the
/// point is out of reach; q_out is then the solution for the nearest reachable point along the
/// same direction (leg fully stretched, fully folded, or inside the ab/ad offset circle).
bool inverse_kinematics(const RobotModel& model, int leg, const Vec3& p_foot_body_m, Vec3& q_out);

/// Nominal stance joint angles of a leg (IK of model.p_foot_nominal_body_m[leg]).
Vec3 nominal_joint_angles(const RobotModel& model, int leg);

/// The leg's moving links at q [ab/ad link (hip and knee rotors included), thigh, shank], each
/// expressed in the body frame: COM from the body origin, inertia about that COM in body axes
/// (model.link_inertial turned by the chain's forward kinematics).
std::array<Inertial, kJointsPerLeg> link_inertials_body(const RobotModel& model, int leg, const Vec3& q_rad);

}  // namespace cmpc
