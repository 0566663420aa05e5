#pragma once
// The ground the feet have felt (blind: proprioception only), as the locomotion controller
// believes it: a plane in the heading frame of the COM,
//   z = z_m + slope * dx + slope_cross * dy,
//   dx =  cos(yaw) (p_x - p_com_x) + sin(yaw) (p_y - p_com_y)   (forward, m)
//   dy = -sin(yaw) (p_x - p_com_x) + cos(yaw) (p_y - p_com_y)   (left, m)
// z_m is the ground under the COM, slope its dz/dx along the heading (stairs, ramps), slope_cross
// its dz/dy across it. Two estimates feed it:
//
// The stance line (the level-ground estimate). Each tick, with the n stance feet's contact points
// (foot centre minus the foot radius in z), the least-squares line through (dx_i, z_i) gives
//   line_slope_meas = (mean(dx z) - mean(dx) mean(z)) / var(dx),   clamped to +-max_slope,
// used only when n >= 2 and var(dx) > min_fore_aft_variance_m2 (feet far enough apart fore-aft;
// one foot, or feet side by side, keep the last line_slope).
//
// The stance plane (the tilt). Each tick, every pair (i, j) of stance feet bearing on the ground
// (GroundFeet::bearing) measures the world
// gradient g = (dz/dx, dz/dy) along the line between them, z_j - z_i = g . d_ij (d_ij: their
// horizontal offset): a diagonal pair of a trot one direction, the next pair the other, a bound's
// pairs the cross slope, a pronk all of it. Pairs on the ground at the same time only, so a drift of
// the body's height estimate between steps is no slope. The least-squares gradient, held to the
// estimate g_prev in the directions no pair measures,
//   (sum d d' + w I) g_meas = sum d dz + w g_prev,    w = min_fore_aft_variance_m2,
// its length clamped to max_slope, is low-passed in the world frame: it turns with the body (after
// a turn on a ramp the slope is across the heading) and sees a cross slope, which the line cannot.
//
// Which one is used: the plane is `tilted` when the tilt atan(|g|) exceeds tilt_enter_deg, and
// stays so until it falls below tilt_leave_deg; never above max_tilt_deg: that steep is taken for
// stairs, whose treads are level (the friction pyramid must not lean) and on which the line was
// tuned (footholds capped by the highest foot, locomotion_controller.hpp). Tilted, slope and slope_cross are g in the
// heading frame; otherwise slope is the line's and slope_cross 0 (on level ground the line is
// what the controller was tuned with, and a tilt of a few degrees on rough ground is mostly noise).
// Then, over the stance feet,
//   z_meas = mean(z - slope dx - slope_cross dy).
// The line, the gradient and z_m are low-passed with alpha = min(1, dt / filter_time_s):
//   x <- x + alpha (x_meas - x).
// With no foot on the ground the plane is kept. Pure functions of (params, plane, feet):
// allocation free, no exceptions.
#include <array>

#include "cmpc/math/types.hpp"

namespace cmpc {

struct GroundPlaneParams {
  double filter_time_s = 0.1;              ///< low-pass time constant of z_m and slope
  double max_slope = 0.7;                  ///< |dz/dx| the estimate allows (0.7: 35 deg)
  double min_fore_aft_variance_m2 = 0.01;  ///< var(dx) of the stance feet below this keeps the slope (~0.2 m apart)
  double tilt_enter_deg = 5.0;             ///< the stance plane's tilt above which it is used
  double tilt_leave_deg = 3.5;             ///< ... and below which the stance line is used again
  double max_tilt_deg = 18.0;              ///< steeper is taken for stairs: the stance line is used
  double bearing_after_s = 0.03;           ///< a foot bears on the ground this long after its touch-down
  double bearing_max_speed_mps = 0.3;      ///< ... and while it moves slower than this (not sliding, not swinging)
};

/// The believed ground plane (see the header comment).
struct GroundPlane {
  double z_m = 0.0;          ///< world z of the ground under the COM
  double slope = 0.0;        ///< dz/dx along the heading in use (positive: rising ahead)
  double slope_cross = 0.0;  ///< dz/dy across the heading in use (positive: rising to the left); 0 unless tilted
  bool tilted = false;       ///< the stance plane is in use (header comment)
  double line_slope = 0.0;   ///< the stance line's dz/dx along the heading
  Eigen::Vector2d gradient_world = Eigen::Vector2d::Zero();  ///< the stance plane's (dz/dx, dz/dy), world
};

/// The tilt of the stance plane, rad (0 on level ground).
double ground_tilt_rad(const GroundPlane& plane);

/// The believed ground's unit normal, world frame: (-dz/dx, -dz/dy, 1) normalised from the
/// stance plane when tilted, exactly (0, 0, 1) otherwise (the MPC's friction pyramid leans with it).
Vec3 ground_normal_world(const GroundPlane& plane);

/// The believed ground's height at the world point p (x, y): the plane at p when tilted, z_m (the
/// ground under the COM) otherwise.
double ground_height_at_m(const GroundPlane& plane, const Vec3& p_com_world_m, double yaw_rad, const Vec3& p_world_m);

/// The stance feet as the estimate reads them.
struct GroundFeet {
  std::array<Vec3, kNumLegs> p_foot_world_m{};  ///< foot (sphere) centres, world frame
  std::array<bool, kNumLegs> contact{};         ///< feet on the ground
  /// ... and bearing on it: the leg feels the ground push back (its force observer), has been
  /// down for GroundPlaneParams::bearing_after_s and moves slower than bearing_max_speed_mps. The
  /// stance plane reads these only: a foot declared down near the ground, or by a force spike in a
  /// fast swing, is not on it yet, and a sliding one is not where it was.
  std::array<bool, kNumLegs> bearing{};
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
