#pragma once
// Rotations in the paper's convention (Sec. III-A): Z-Y-X Euler angles Theta = [roll, pitch, yaw]
// with R = Rz(yaw) Ry(pitch) Rx(roll) mapping body to world coordinates (eq. 8).
#include "cmpc/math/types.hpp"

namespace cmpc {

/// [x]_x: the skew-symmetric matrix with skew(x) * y = x.cross(y).
Mat3 skew(const Vec3& x);

/// Positive rotation by angle_rad about the x, y or z axis.
Mat3 rot_x(double angle_rad);
Mat3 rot_y(double angle_rad);
Mat3 rot_z(double angle_rad);

/// Eq. (8): body-to-world rotation from Z-Y-X Euler angles rpy_rad = [roll, pitch, yaw].
Mat3 rotation_from_rpy(const Vec3& rpy_rad);

/// Inverse of eq. (8): Z-Y-X Euler angles [roll, pitch, yaw] of a body-to-world rotation.
/// Pitch is in [-pi/2, pi/2], roll and yaw in (-pi, pi]. At pitch = +-pi/2 (gimbal lock) roll is
/// set to zero and the yaw carries the remaining rotation.
Vec3 rpy_from_rotation(const Mat3& R_body_to_world);

/// Eq. (9): the matrix E(Theta) with omega_world = E * Theta_dot.
Mat3 euler_rate_to_omega_world(const Vec3& rpy_rad);

/// Eq. (10): the exact inverse of eq. (9), Theta_dot = E^-1 omega_world. Requires cos(pitch) != 0.
Mat3 omega_world_to_euler_rate(const Vec3& rpy_rad);

/// Eqs. (11)-(12): the small roll/pitch approximation Theta_dot ~= Rz(yaw)^T omega_world.
Mat3 omega_world_to_euler_rate_approx(double yaw_rad);

/// Eq. (14): the inertia tensor in world coordinates, R I_body R^T.
Mat3 inertia_world(const Mat3& R_body_to_world, const Mat3& I_body);

/// Eq. (15): the small roll/pitch approximation of eq. (14), Rz(yaw) I_body Rz(yaw)^T.
Mat3 inertia_world_approx(double yaw_rad, const Mat3& I_body);

/// Wrap an angle to (-pi, pi].
double wrap_angle(double angle_rad);

/// The frame of ground with unit normal n (world): rows t1, t2, n with
///   t1 = (e_x - (e_x . n) n) / |e_x - (e_x . n) n|,   t2 = n x t1
/// (exactly the identity for n = e_z). Frame * f gives a world force's components along the
/// ground and along its normal (the friction pyramid's frame, mpc/condense.hpp).
Mat3 ground_frame(const Vec3& normal);

}  // namespace cmpc
