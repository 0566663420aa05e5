#pragma once
// Fixed-size linear-algebra types used across the controller. Frames are carried in variable
// names (p_world, v_body); units in names or comments (SI throughout).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace cmpc {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Vec12 = Eigen::Matrix<double, 12, 1>;

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

/// Leg order (paper and docs/architecture.md): 0 front right, 1 front left, 2 hind right, 3 hind left.
enum Leg : int { kFrontRight = 0, kFrontLeft = 1, kHindRight = 2, kHindLeft = 3 };
/// Side sign of a leg: -1 for right legs, +1 for left legs (y of the hip in the body frame).
inline constexpr double leg_side_sign(int leg) { return (leg % 2 == 0) ? -1.0 : 1.0; }
/// Fore-aft sign of a leg: +1 for front legs, -1 for hind legs.
inline constexpr double leg_front_sign(int leg) { return leg < 2 ? 1.0 : -1.0; }

}  // namespace cmpc
