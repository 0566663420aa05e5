#include "cmpc/estimate/ground_plane.hpp"

#include <algorithm>
#include <cmath>

namespace cmpc {

GroundPlane level_ground_under_feet(const GroundFeet& feet) {
  double z = 0.0;
  for (const Vec3& p : feet.p_foot_world_m) z += p.z();
  return GroundPlane{z / kNumLegs - feet.foot_radius_m, 0.0};
}

void update_ground_plane(const GroundPlaneParams& params, const GroundFeet& feet, const Vec3& p_com_world_m,
                         double yaw_rad, double dt_s, GroundPlane& plane) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!feet.contact[leg]) continue;
    const Vec3 rel = feet.p_foot_world_m[leg] - p_com_world_m;
    const double dx = c * rel.x() + s * rel.y();
    const double z = feet.p_foot_world_m[leg].z() - feet.foot_radius_m;
    sx += dx;
    sz += z;
    sxx += dx * dx;
    sxz += dx * z;
    ++n;
  }
  if (n == 0) return;
  const double alpha = std::min(1.0, dt_s / params.filter_time_s);
  const double var = sxx / n - (sx / n) * (sx / n);
  if (n >= 2 && var > params.min_fore_aft_variance_m2) {
    const double slope = std::clamp((sxz / n - (sx / n) * (sz / n)) / var, -params.max_slope, params.max_slope);
    plane.slope += alpha * (slope - plane.slope);
  }
  const double a = sz / n - plane.slope * sx / n;
  plane.z_m += alpha * (a - plane.z_m);
}

}  // namespace cmpc
