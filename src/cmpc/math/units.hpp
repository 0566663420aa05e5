#pragma once
// Angle units, in one place. Names carry the unit they convert to: x_deg = x_rad * kRadToDeg.
#include <numbers>

namespace cmpc {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadToDeg = 180.0 / kPi;  ///< degrees per radian
inline constexpr double kDegToRad = kPi / 180.0;  ///< radians per degree

}  // namespace cmpc
