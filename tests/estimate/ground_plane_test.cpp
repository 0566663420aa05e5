// The felt ground plane (src/cmpc/estimate/ground_plane.hpp): the least-squares line through the
// stance feet along the heading, clamped and low-passed.
#include <gtest/gtest.h>

#include <cmath>

#include "cmpc/estimate/ground_plane.hpp"

namespace cmpc {
namespace {

constexpr double kRadius = 0.02;

// Four feet at forward distances dx (heading yaw) from a COM at (1, 2, 0.5), on z = z0 + slope dx.
GroundFeet feet_on_line(double z0, double slope, double yaw, const std::array<double, kNumLegs>& dx,
                        const std::array<double, kNumLegs>& side) {
  GroundFeet f;
  f.foot_radius_m = kRadius;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double x = std::cos(yaw) * dx[leg] - std::sin(yaw) * side[leg];
    const double y = std::sin(yaw) * dx[leg] + std::cos(yaw) * side[leg];
    f.p_foot_world_m[leg] = Vec3(1.0 + x, 2.0 + y, z0 + slope * dx[leg] + kRadius);
    f.contact[leg] = true;
  }
  return f;
}

const Vec3 kCom(1.0, 2.0, 0.5);
const std::array<double, kNumLegs> kDx = {0.35, 0.35, -0.35, -0.35};
const std::array<double, kNumLegs> kSide = {-0.15, 0.15, -0.15, 0.15};

TEST(GroundPlane, LevelGroundIsTheFeetsMeanContactHeight) {
  GroundFeet f = feet_on_line(0.0, 0.0, 0.0, kDx, kSide);
  f.p_foot_world_m[0].z() += 0.08;
  const GroundPlane g = level_ground_under_feet(f);
  EXPECT_NEAR(g.z_m, 0.02, 1e-12);
  EXPECT_EQ(g.slope, 0.0);
}

TEST(GroundPlane, FitsTheStanceFeetsLineAlongTheHeading) {
  const GroundPlaneParams p;
  for (double yaw : {0.0, 0.7, M_PI / 2, -2.5}) {
    const GroundFeet f = feet_on_line(0.05, 0.2, yaw, kDx, kSide);
    GroundPlane g;
    update_ground_plane(p, f, kCom, yaw, p.filter_time_s, g);  // alpha = 1: the measurement itself
    EXPECT_NEAR(g.slope, 0.2, 1e-12) << "yaw " << yaw;
    EXPECT_NEAR(g.z_m, 0.05, 1e-12) << "yaw " << yaw;
  }
}

TEST(GroundPlane, LowPassesWithTheFilterTime) {
  const GroundPlaneParams p;
  const GroundFeet f = feet_on_line(0.1, 0.0, 0.0, kDx, kSide);
  GroundPlane g;
  update_ground_plane(p, f, kCom, 0.0, 0.001, g);
  EXPECT_NEAR(g.z_m, 0.1 * 0.001 / p.filter_time_s, 1e-15);
  for (int i = 0; i < 2000; ++i) update_ground_plane(p, f, kCom, 0.0, 0.001, g);
  EXPECT_NEAR(g.z_m, 0.1, 1e-9);
}

TEST(GroundPlane, SlopeIsClampedAndKeptWithoutAForeAftSpread) {
  GroundPlaneParams p;
  GroundPlane g;
  update_ground_plane(p, feet_on_line(0.0, 3.0, 0.0, kDx, kSide), kCom, 0.0, p.filter_time_s, g);
  EXPECT_NEAR(g.slope, p.max_slope, 1e-12);
  // feet side by side (no fore-aft spread): the slope stays, the height follows with it
  g.slope = 0.3;
  const GroundFeet side_by_side = feet_on_line(0.2, 0.0, 0.0, {0.05, 0.05, 0.05, 0.05}, kSide);
  update_ground_plane(p, side_by_side, kCom, 0.0, p.filter_time_s, g);
  EXPECT_EQ(g.slope, 0.3);
  EXPECT_NEAR(g.z_m, 0.2 - 0.3 * 0.05, 1e-12);
  // one foot down: the slope stays too
  GroundFeet one = feet_on_line(0.1, 0.5, 0.0, kDx, kSide);
  one.contact = {true, false, false, false};
  update_ground_plane(p, one, kCom, 0.0, p.filter_time_s, g);
  EXPECT_EQ(g.slope, 0.3);
  // a larger spread threshold turns the fit off
  p.min_fore_aft_variance_m2 = 1.0;
  update_ground_plane(p, feet_on_line(0.0, 0.1, 0.0, kDx, kSide), kCom, 0.0, p.filter_time_s, g);
  EXPECT_EQ(g.slope, 0.3);
}

TEST(GroundPlane, NoFootDownKeepsThePlane) {
  const GroundPlaneParams p;
  GroundFeet f = feet_on_line(0.3, 0.2, 0.0, kDx, kSide);
  f.contact = {false, false, false, false};
  GroundPlane g{0.1, -0.1};
  update_ground_plane(p, f, kCom, 0.0, p.filter_time_s, g);
  EXPECT_EQ(g.z_m, 0.1);
  EXPECT_EQ(g.slope, -0.1);
}

}  // namespace
}  // namespace cmpc
