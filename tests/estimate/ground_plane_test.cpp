// The felt ground plane (src/cmpc/estimate/ground_plane.hpp): the least-squares line through the
// stance feet along the heading, or on tilted ground the plane through the four feet's last
// contact points; clamped and low-passed.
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
    f.bearing[leg] = true;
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
    // alpha = 1: the measurement itself (the stance plane's pull to its last value vanishing)
    for (int i = 0; i < 100; ++i) update_ground_plane(p, f, kCom, yaw, p.filter_time_s, g);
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
  p.tilt_enter_deg = p.tilt_leave_deg = 45.0;  // the stance line alone
  GroundPlane g;
  update_ground_plane(p, feet_on_line(0.0, 3.0, 0.0, kDx, kSide), kCom, 0.0, p.filter_time_s, g);
  EXPECT_NEAR(g.slope, p.max_slope, 1e-12);
  // feet side by side (no fore-aft spread): the slope stays, the height follows with it
  g.line_slope = 0.3;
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

// Four feet on the world plane z = z0 + gx x + gy y (contact points: centres minus the radius).
GroundFeet feet_on_plane(double z0, double gx, double gy, double yaw) {
  GroundFeet f;
  f.foot_radius_m = kRadius;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double x = 1.0 + std::cos(yaw) * kDx[leg] - std::sin(yaw) * kSide[leg];
    const double y = 2.0 + std::sin(yaw) * kDx[leg] + std::cos(yaw) * kSide[leg];
    f.p_foot_world_m[leg] = Vec3(x, y, z0 + gx * x + gy * y + kRadius);
    f.contact[leg] = true;
    f.bearing[leg] = true;
  }
  return f;
}

TEST(GroundPlane, TheStancePlaneSeesTheCrossSlopeAndTurnsWithTheBody) {
  const GroundPlaneParams p;
  const double gx = 0.2, gy = 0.1;
  for (double yaw : {0.0, M_PI / 2, -2.5}) {
    const GroundFeet f = feet_on_plane(0.05, gx, gy, yaw);
    GroundPlane g = level_ground_under_feet(f);
    for (int i = 0; i < 100; ++i) update_ground_plane(p, f, kCom, yaw, p.filter_time_s, g);  // alpha = 1
    ASSERT_TRUE(g.tilted);
    EXPECT_NEAR(g.gradient_world.x(), gx, 1e-12);
    EXPECT_NEAR(g.gradient_world.y(), gy, 1e-12);
    EXPECT_NEAR(g.slope, std::cos(yaw) * gx + std::sin(yaw) * gy, 1e-12) << "yaw " << yaw;
    EXPECT_NEAR(g.slope_cross, -std::sin(yaw) * gx + std::cos(yaw) * gy, 1e-12) << "yaw " << yaw;
    EXPECT_NEAR(g.z_m, 0.05 + gx * kCom.x() + gy * kCom.y(), 1e-12);
    EXPECT_NEAR(ground_tilt_rad(g), std::atan(std::hypot(gx, gy)), 1e-12);
    const Vec3 n = ground_normal_world(g);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_NEAR(n.dot(Vec3(1.0, 0.0, gx)), 0.0, 1e-12);  // normal to the plane's directions
    EXPECT_NEAR(n.dot(Vec3(0.0, 1.0, gy)), 0.0, 1e-12);
    const Vec3 q(3.0, -1.0, 0.0);
    EXPECT_NEAR(ground_height_at_m(g, kCom, yaw, q), 0.05 + gx * q.x() + gy * q.y(), 1e-12);
  }
}

TEST(GroundPlane, PairsMeasureTheirDirectionAndKeepTheRest) {
  // bounding: the front pair, then the hind pair on the ground. Side by side, they measure the
  // cross slope; the slope along the heading (from four feet earlier) is kept, and so is it by
  // the line, which sees no fore-aft spread.
  const GroundPlaneParams p;
  GroundPlane g = level_ground_under_feet(feet_on_plane(0.0, 0.0, 0.0, 0.0));
  for (int i = 0; i < 100; ++i) update_ground_plane(p, feet_on_plane(0.0, -0.25, 0.0, 0.0), kCom, 0.0, p.filter_time_s, g);
  ASSERT_TRUE(g.tilted);
  ASSERT_NEAR(g.slope, -0.25, 1e-12);
  GroundFeet front = feet_on_plane(0.0, -0.1, 0.15, 0.0), hind = front;
  front.contact = front.bearing = {true, true, false, false};
  hind.contact = hind.bearing = {false, false, true, true};
  for (int i = 0; i < 200; ++i) {
    update_ground_plane(p, front, kCom, 0.0, p.filter_time_s, g);
    update_ground_plane(p, hind, kCom, 0.0, p.filter_time_s, g);
  }
  EXPECT_NEAR(g.slope, -0.25, 1e-9);       // not measured: kept
  EXPECT_NEAR(g.slope_cross, 0.15, 1e-9);  // measured
  // a height drift between the pairs is no slope: the hind pair 5 cm lower does not tilt it
  for (int leg : {2, 3}) hind.p_foot_world_m[leg].z() -= 0.05;
  for (int i = 0; i < 20; ++i) {
    update_ground_plane(p, front, kCom, 0.0, p.filter_time_s, g);
    update_ground_plane(p, hind, kCom, 0.0, p.filter_time_s, g);
  }
  EXPECT_NEAR(g.slope, -0.25, 1e-9);
  EXPECT_NEAR(g.slope_cross, 0.15, 1e-9);
}

TEST(GroundPlane, TiltHasHysteresisAndLevelGroundKeepsTheLine) {
  const GroundPlaneParams p;
  const double deg = M_PI / 180.0;  // enter 5 deg, leave 3.5 deg, at most 18 deg
  const double between = std::tan(4.2 * deg), below = std::tan(3.0 * deg), above = std::tan(5.5 * deg);
  GroundPlane g = level_ground_under_feet(feet_on_plane(0.0, 0.0, 0.0, 0.0));
  auto settle = [&](double gx) {
    for (int i = 0; i < 100; ++i) update_ground_plane(p, feet_on_plane(0.0, gx, 0.0, 0.0), kCom, 0.0, p.filter_time_s, g);
  };
  settle(between);
  EXPECT_FALSE(g.tilted);  // 4.2 deg from level: not yet
  EXPECT_EQ(g.slope, g.line_slope);
  EXPECT_EQ(g.slope_cross, 0.0);
  EXPECT_EQ(ground_normal_world(g), Vec3::UnitZ());
  EXPECT_EQ(ground_height_at_m(g, kCom, 0.0, Vec3(5.0, 0.0, 0.0)), g.z_m);
  settle(above);
  EXPECT_TRUE(g.tilted);
  settle(between);
  EXPECT_TRUE(g.tilted);  // 4.2 deg from tilted: stays
  settle(below);
  EXPECT_FALSE(g.tilted);
  settle(std::tan(25.0 * deg));  // steeper than max_tilt_deg: stairs, the line
  EXPECT_FALSE(g.tilted);
  EXPECT_EQ(g.slope, g.line_slope);
}

}  // namespace
}  // namespace cmpc
