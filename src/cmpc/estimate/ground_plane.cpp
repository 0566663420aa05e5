#include "cmpc/estimate/ground_plane.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace cmpc {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;


/// The world gradient from the stance feet's height differences (header comment): false when
/// fewer than two feet are down.
bool stance_gradient(const GroundPlaneParams& params, const GroundFeet& feet, const Eigen::Vector2d& prior,
                     Eigen::Vector2d& g) {
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  int pairs = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!(feet.contact[i] && feet.bearing[i])) continue;
    for (int j = i + 1; j < kNumLegs; ++j) {
      if (!(feet.contact[j] && feet.bearing[j])) continue;
      const Vec3 d = feet.p_foot_world_m[j] - feet.p_foot_world_m[i];
      M += d.head<2>() * d.head<2>().transpose();
      r += d.head<2>() * d.z();
      ++pairs;
    }
  }
  if (pairs == 0) return false;
  const double w = params.min_fore_aft_variance_m2;
  g = (M + w * Eigen::Matrix2d::Identity()).ldlt().solve(r + w * prior);
  if (!g.allFinite()) return false;
  const double length = g.norm();
  if (length > params.max_slope) g *= params.max_slope / length;
  return true;
}

}  // namespace

GroundPlane level_ground_under_feet(const GroundFeet& feet) {
  GroundPlane plane;
  double z = 0.0;
  for (const Vec3& p : feet.p_foot_world_m) z += p.z();
  plane.z_m = z / kNumLegs - feet.foot_radius_m;
  return plane;
}

double ground_tilt_rad(const GroundPlane& plane) { return std::atan(plane.gradient_world.norm()); }

Vec3 ground_normal_world(const GroundPlane& plane) {
  if (!plane.tilted) return Vec3::UnitZ();
  return Vec3(-plane.gradient_world.x(), -plane.gradient_world.y(), 1.0).normalized();
}

double ground_height_at_m(const GroundPlane& plane, const Vec3& p_com_world_m, double yaw_rad, const Vec3& p_world_m) {
  if (!plane.tilted) return plane.z_m;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Vec3 rel = p_world_m - p_com_world_m;
  return plane.z_m + plane.slope * (c * rel.x() + s * rel.y()) + plane.slope_cross * (-s * rel.x() + c * rel.y());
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
  // the stance line
  const double var = sxx / n - (sx / n) * (sx / n);
  if (n >= 2 && var > params.min_fore_aft_variance_m2) {
    const double slope = std::clamp((sxz / n - (sx / n) * (sz / n)) / var, -params.max_slope, params.max_slope);
    plane.line_slope += alpha * (slope - plane.line_slope);
  }
  // the stance plane, and which of the two is used
  Eigen::Vector2d g;
  if (stance_gradient(params, feet, plane.gradient_world, g)) plane.gradient_world += alpha * (g - plane.gradient_world);
  const double tilt = ground_tilt_rad(plane);
  plane.tilted = tilt > (plane.tilted ? params.tilt_leave_deg : params.tilt_enter_deg) * kDegToRad &&
                 tilt < params.max_tilt_deg * kDegToRad;
  if (plane.tilted) {
    const Eigen::Vector2d& gw = plane.gradient_world;
    plane.slope = c * gw.x() + s * gw.y();
    plane.slope_cross = -s * gw.x() + c * gw.y();
  } else {
    plane.slope = plane.line_slope;
    plane.slope_cross = 0.0;
  }
  // the height under the COM
  double a = sz / n - plane.slope * sx / n;
  if (plane.tilted) {
    a = 0.0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!feet.contact[leg]) continue;
      const Vec3 rel = feet.p_foot_world_m[leg] - p_com_world_m;
      const double z = feet.p_foot_world_m[leg].z() - feet.foot_radius_m;
      a += z - plane.slope * (c * rel.x() + s * rel.y()) - plane.slope_cross * (-s * rel.x() + c * rel.y());
    }
    a /= n;
  }
  plane.z_m += alpha * (a - plane.z_m);
}

}  // namespace cmpc
