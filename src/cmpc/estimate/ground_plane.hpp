#pragma once
// The ground the feet have felt (blind: proprioception only), as the locomotion controller
// believes it: a plane along the heading through the stance feet,
//   z = z_m + slope * dx,    dx = cos(yaw) (p_x - p_com_x) + sin(yaw) (p_y - p_com_y)
// (dx: forward distance from the COM in the heading frame, m; z: world height of the ground, m).
// z_m is the ground under the COM, slope its dz/dx along the heading (stairs, ramps).
//
// Each tick, with the n stance feet's contact points (foot centre minus the foot radius in z),
// the least-squares line through (dx_i, z_i) gives
//   slope_meas = (mean(dx z) - mean(dx) mean(z)) / var(dx),   clamped to +-max_slope,
// used only when n >= 2 and var(dx) > min_fore_aft_variance_m2 (feet far enough apart fore-aft;
// one foot, or feet side by side, keep the last slope), and
//   z_meas = mean(z) - slope mean(dx)          (with the filtered slope).
// Both are low-passed with alpha = min(1, dt / filter_time_s):
//   slope <- slope + alpha (slope_meas - slope),   z_m <- z_m + alpha (z_meas - z_m).
// With no foot on the ground the plane is kept. Pure functions of (params, plane, feet):
// allocation free, no exceptions.
#include <array>

#include "cmpc/math/types.hpp"

namespace cmpc {

struct GroundPlaneParams {
  double filter_time_s = 0.1;              ///< low-pass time constant of z_m and slope
  double max_slope = 0.7;                  ///< |dz/dx| the estimate allows (0.7: 35 deg)
  double min_fore_aft_variance_m2 = 0.01;  ///< var(dx) of the stance feet below this keeps the slope (~0.2 m apart)
};

/// The believed ground plane (see the header comment).
struct GroundPlane {
  double z_m = 0.0;    ///< world z of the ground under the COM
  double slope = 0.0;  ///< dz/dx along the heading (positive: rising ahead)
};

/// The stance feet as the estimate reads them.
struct GroundFeet {
  std::array<Vec3, kNumLegs> p_foot_world_m{};  ///< foot (sphere) centres, world frame
  std::array<bool, kNumLegs> contact{};         ///< feet on the ground
  double foot_radius_m = 0.0;                   ///< contact point = centre - radius in z
};

/// Level ground under the feet at the start of locomotion: z_m = mean of the four feet's
/// contact heights, slope 0.
GroundPlane level_ground_under_feet(const GroundFeet& feet);

/// One tick of the estimate (header comment) from the stance feet, the COM position and the
/// heading yaw_rad; dt_s is the tick.
void update_ground_plane(const GroundPlaneParams& params, const GroundFeet& feet, const Vec3& p_com_world_m,
                         double yaw_rad, double dt_s, GroundPlane& plane);

}  // namespace cmpc
