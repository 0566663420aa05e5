#include "cmpc/robot/leg_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "cmpc/math/rotation.hpp"

namespace cmpc {

namespace {

/// Geometry of the chain at q, body frame: computed once per call, shared by every pass.
struct ChainGeometry {
  std::array<Vec3, 3> axis;     ///< joint axes
  std::array<Vec3, 3> origin;   ///< joint points (link frame origins)
  std::array<Mat3, 3> R;        ///< link frame -> body
  std::array<Vec3, 3> r_com;    ///< link COM relative to its origin
  std::array<Mat3, 3> I_body;   ///< link inertia about its COM, body axes
  Vec3 foot = Vec3::Zero();
};

/// Velocities and accelerations of the chain for given (dq, ddq) and base acceleration.
struct ChainMotion {
  std::array<Vec3, 3> w, dw;    ///< link angular velocity and acceleration
  std::array<Vec3, 3> a_origin; ///< acceleration of each link origin
};

/// Joint axis in the parent link frame (which is the body frame at q = 0).
Vec3 local_axis(int joint) { return joint == kAbad ? Vec3::UnitX() : Vec3(-Vec3::UnitY()); }

/// Offset of joint k's point from joint k-1's point, in link k-1's frame (k >= 1), and of the foot.
Vec3 joint_offset(const RobotModel& m, int leg, int joint) {
  if (joint == kHip) return Vec3(0.0, leg_side_sign(leg) * m.abad_link_m, 0.0);
  if (joint == kKnee) return Vec3(0.0, 0.0, -m.thigh_m);
  return foot_from_knee_m(m, leg);  // foot, from the knee
}

void chain_geometry(const RobotModel& m, int leg, const Vec3& q, ChainGeometry& g) {
  Mat3 R_parent = Mat3::Identity();
  Vec3 p_parent = m.p_abad_body_m[leg];
  for (int j = 0; j < 3; ++j) {
    g.origin[j] = j == 0 ? p_parent : Vec3(p_parent + R_parent * joint_offset(m, leg, j));
    g.axis[j] = R_parent * local_axis(j);
    g.R[j] = R_parent * Eigen::AngleAxisd(q[j], local_axis(j)).toRotationMatrix();
    const Inertial& in = m.link_inertial[leg][j];
    g.r_com[j] = g.R[j] * in.com_m;
    g.I_body[j] = g.R[j] * in.inertia_kgm2 * g.R[j].transpose();
    R_parent = g.R[j];
    p_parent = g.origin[j];
  }
  g.foot = g.origin[2] + g.R[2] * joint_offset(m, leg, 3);
}

/// Forward recursion of velocities and accelerations; a_base is the acceleration imposed on the
/// trunk (minus gravity for the gravity trick).
void chain_motion(const ChainGeometry& g, const Vec3& dq, const Vec3& ddq, const Vec3& a_base, ChainMotion& k) {
  Vec3 w_parent = Vec3::Zero(), dw_parent = Vec3::Zero(), a_parent = a_base;
  for (int j = 0; j < 3; ++j) {
    const Vec3 d = j == 0 ? Vec3::Zero() : Vec3(g.origin[j] - g.origin[j - 1]);
    k.a_origin[j] = a_parent + dw_parent.cross(d) + w_parent.cross(w_parent.cross(d));
    k.w[j] = w_parent + g.axis[j] * dq[j];
    k.dw[j] = dw_parent + g.axis[j] * ddq[j] + w_parent.cross(g.axis[j] * dq[j]);
    w_parent = k.w[j];
    dw_parent = k.dw[j];
    a_parent = k.a_origin[j];
  }
}

/// Inverse dynamics tau(q, dq, ddq) with base acceleration a_base (= -gravity for gravity),
/// recursive Newton-Euler with moments about each joint point.
Vec3 rnea(const RobotModel& m, int leg, const ChainGeometry& g, const Vec3& dq, const Vec3& ddq, const Vec3& a_base) {
  ChainMotion k;
  chain_motion(g, dq, ddq, a_base, k);
  Vec3 f_child = Vec3::Zero(), n_child = Vec3::Zero();
  Vec3 tau;
  for (int j = 2; j >= 0; --j) {
    const Inertial& in = m.link_inertial[leg][j];
    const Vec3& r = g.r_com[j];
    const Vec3 a_com = k.a_origin[j] + k.dw[j].cross(r) + k.w[j].cross(k.w[j].cross(r));
    const Vec3 F = in.mass_kg * a_com;
    const Vec3 N = g.I_body[j] * k.dw[j] + k.w[j].cross(g.I_body[j] * k.w[j]);
    // force and moment (about this joint's point) that the parent exerts on link j
    const Vec3 lever = j < 2 ? Vec3(g.origin[j + 1] - g.origin[j]) : Vec3::Zero();
    const Vec3 f = F + f_child;
    const Vec3 n = N + r.cross(F) + n_child + lever.cross(f_child);
    tau[j] = g.axis[j].dot(n) + m.armature_kgm2[j] * ddq[j];
    f_child = f;
    n_child = n;
  }
  return tau;
}

Mat3 jacobian_from(const ChainGeometry& g) {
  Mat3 J;
  for (int j = 0; j < 3; ++j) J.col(j) = g.axis[j].cross(g.foot - g.origin[j]);
  return J;
}

/// (J M^-1 J^T)^-1 with the eigenvalues of J M^-1 J^T floored (see the header).
Mat3 operational_space_inertia(const Mat3& J, const Mat3& M) {
  const Mat3 A = J * M.ldlt().solve(J.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(0.5 * (A + A.transpose()));
  const Vec3 inv = eig.eigenvalues().cwiseMax(1e-3).cwiseInverse();
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

Vec3 foot_position_body(const RobotModel& model, int leg, const Vec3& q_rad) {
  ChainGeometry g;
  chain_geometry(model, leg, q_rad, g);
  return g.foot;
}

Vec3 shank_angular_velocity_body(const Vec3& w_b, const Vec3& q, const Vec3& dq) {
  return w_b + Vec3::UnitX() * dq[kAbad] + rot_x(q[kAbad]) * Vec3(-Vec3::UnitY()) * (dq[kHip] + dq[kKnee]);
}

Mat3 foot_jacobian_body(const RobotModel& model, int leg, const Vec3& q_rad) {
  ChainGeometry g;
  chain_geometry(model, leg, q_rad, g);
  return jacobian_from(g);
}

void compute_leg_dynamics(const RobotModel& model, int leg, const Vec3& q, const Vec3& dq,
                          const Vec3& gravity_body_mps2, LegDynamics& out) {
  ChainGeometry g;
  chain_geometry(model, leg, q, g);
  out.p_foot_body_m = g.foot;
  out.J = jacobian_from(g);
  out.v_foot_body_mps = out.J * dq;
  // foot acceleration at ddq = 0: the shank origin's acceleration plus rigid-body terms
  ChainMotion k;
  chain_motion(g, dq, Vec3::Zero(), Vec3::Zero(), k);
  const Vec3 r = g.foot - g.origin[2];
  out.Jdot_qdot = k.a_origin[2] + k.dw[2].cross(r) + k.w[2].cross(k.w[2].cross(r));
  for (int j = 0; j < 3; ++j) out.M.col(j) = rnea(model, leg, g, Vec3::Zero(), Vec3::Unit(j), Vec3::Zero());
  out.M = 0.5 * (out.M + out.M.transpose());
  out.c_Nm = rnea(model, leg, g, dq, Vec3::Zero(), Vec3::Zero());
  out.g_Nm = rnea(model, leg, g, Vec3::Zero(), Vec3::Zero(), -gravity_body_mps2);
  out.Lambda = operational_space_inertia(out.J, out.M);
}

Vec3 gravity_torques_Nm(const RobotModel& model, int leg, const Vec3& q, const Vec3& gravity_body_mps2) {
  ChainGeometry g;
  chain_geometry(model, leg, q, g);
  return rnea(model, leg, g, Vec3::Zero(), Vec3::Zero(), -gravity_body_mps2);
}

bool inverse_kinematics(const RobotModel& model, int leg, const Vec3& p_foot_body_m, Vec3& q_out) {
  const double side = leg_side_sign(leg);
  // the foot offset's y lies along the hip and knee axes: it lengthens the ab/ad offset; its x and
  // z turn the shank into an effective link of length l3 at angle alpha (forward) from its axis
  const Vec3& off = model.foot_offset_m;
  const double l1 = model.abad_link_m + off.y(), l2 = model.thigh_m;
  const double l3 = std::hypot(off.x(), model.shank_m - off.z());
  const double alpha = std::atan2(off.x(), model.shank_m - off.z());
  const Vec3 p = p_foot_body_m - model.p_abad_body_m[leg];
  bool reachable = true;
  // ab/ad: in the y-z plane the foot is Rx(q0) (side*l1, z_leg) with z_leg < 0 (leg below)
  double r_yz2 = p.y() * p.y() + p.z() * p.z();
  if (r_yz2 < l1 * l1 + 1e-12) {
    reachable = false;
    r_yz2 = l1 * l1 + 1e-12;
  }
  const double z_leg = -std::sqrt(r_yz2 - l1 * l1);
  const double q0 = wrap_angle(std::atan2(p.z(), p.y()) - std::atan2(z_leg, side * l1));
  // sagittal plane of the leg: foot at (x, z_leg) from the hip
  double dist = std::hypot(p.x(), z_leg);
  const double d_max = (l2 + l3) * (1.0 - 1e-9), d_min = std::abs(l2 - l3) + 1e-9;
  if (dist > d_max || dist < d_min) reachable = false;
  dist = std::clamp(dist, d_min, d_max);
  const double cos_knee = std::clamp((dist * dist - l2 * l2 - l3 * l3) / (2.0 * l2 * l3), -1.0, 1.0);
  const double q2 = std::acos(cos_knee);  // of the effective shank
  const double phi = std::atan2(p.x(), -z_leg);  // foot direction from straight down, forward positive
  const double q1 = phi - std::atan2(l3 * std::sin(q2), l2 + l3 * std::cos(q2));
  q_out = Vec3(q0, q1, q2 - alpha);
  return reachable;
}

std::array<Inertial, kJointsPerLeg> link_inertials_body(const RobotModel& model, int leg, const Vec3& q_rad) {
  ChainGeometry g;
  chain_geometry(model, leg, q_rad, g);
  std::array<Inertial, kJointsPerLeg> out;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    out[j].mass_kg = model.link_inertial[leg][j].mass_kg;
    out[j].com_m = g.origin[j] + g.r_com[j];
    out[j].inertia_kgm2 = g.I_body[j];
  }
  return out;
}

Vec3 nominal_joint_angles(const RobotModel& model, int leg) {
  Vec3 q;
  inverse_kinematics(model, leg, model.p_foot_nominal_body_m[leg], q);
  return q;
}

}  // namespace cmpc
