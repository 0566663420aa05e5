#pragma once
// Single-rigid-body dynamics of Sec. III: the continuous linear model of eqs. (16)-(17).
// State (13): x = [Theta (roll, pitch, yaw), p_world, omega_world, pdot_world, g], where the
// 13th state holds the signed gravity g_z (= -9.8) so that gravity enters linearly (eq. 17).
// Input: u = [f_1; ...; f_n] world-frame ground reaction forces (3n).
#include <Eigen/Core>

#include "cmpc/math/types.hpp"

namespace cmpc {

inline constexpr int kStateDim = 13;
/// Named offsets into the SRBD state (never raw indices).
inline constexpr int kTheta = 0;   ///< roll, pitch, yaw (rad)
inline constexpr int kPos = 3;     ///< p_world (m)
inline constexpr int kOmega = 6;   ///< omega_world (rad/s)
inline constexpr int kVel = 9;     ///< pdot_world (m/s)
inline constexpr int kGravity = 12;///< g_z (m/s^2), constant, negative

using StateVec = Eigen::Matrix<double, kStateDim, 1>;
using StateMat = Eigen::Matrix<double, kStateDim, kStateDim>;
/// B for four feet: 13 x 12 (columns 3*leg .. 3*leg+2 are foot `leg`'s force).
using InputMat = Eigen::Matrix<double, kStateDim, 3 * kNumLegs>;

/// The rigid body the MPC plans for (Table I): mass and body-frame inertia about the COM.
struct SrbdBody {
  double mass_kg = 43.0;
  Mat3 inertia_body_kgm2 = Vec3(0.41, 2.1, 2.1).asDiagonal();
};

/// Eq. (16)-(17): A_c(psi). Theta_dot = Rz(psi)^T omega (eq. 12), p_dot = pdot, and
/// d/dt pdot_z = g (the gravity state). omega_dot and the gravity state have no drift.
StateMat srbd_A_continuous(double yaw_rad);

/// Eq. (16)-(17): B_c(r_1..r_4, psi) for all four feet. r_world[i] is foot i's position relative
/// to the COM in world coordinates; the world inertia is approximated by eq. (15).
/// Rows: omega_dot = I_hat^-1 [r_i]_x f_i, pddot = f_i / m.
InputMat srbd_B_continuous(const SrbdBody& body, double yaw_rad, const std::array<Vec3, kNumLegs>& r_world_m);

}  // namespace cmpc
