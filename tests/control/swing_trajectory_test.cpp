#include <gtest/gtest.h>

#include "cmpc/control/swing_trajectory.hpp"

namespace cmpc {
namespace {

TEST(SwingTrajectory, EndPointsApexAndZeroEndVelocities) {
  const Vec3 p0(0.0, 0.1, 0.0), p1(0.2, 0.12, 0.05);
  const double h = 0.1, T = 0.2;
  const SwingPoint a = swing_reference(p0, p1, h, 0.0, T);
  const SwingPoint b = swing_reference(p0, p1, h, 1.0, T);
  const SwingPoint mid = swing_reference(p0, p1, h, 0.5, T);
  EXPECT_LT((a.p_world_m - p0).norm(), 1e-15);
  EXPECT_LT((b.p_world_m - p1).norm(), 1e-15);
  EXPECT_LT(a.v_world_mps.norm(), 1e-15);
  EXPECT_LT(b.v_world_mps.norm(), 1e-15);
  EXPECT_NEAR(mid.p_world_m.z(), 0.05 + h, 1e-15);
  EXPECT_NEAR(mid.v_world_mps.z(), 0.0, 1e-12);
}

TEST(SwingTrajectory, VelocityAndAccelerationAreDerivatives) {
  const Vec3 p0(0.0, 0.0, 0.0), p1(0.3, -0.1, 0.0);
  const double T = 0.25, h = 1e-6;
  for (double phase : {0.1, 0.3, 0.45, 0.6, 0.9}) {
    const SwingPoint s = swing_reference(p0, p1, 0.08, phase, T);
    const SwingPoint sp = swing_reference(p0, p1, 0.08, phase + h / T, T);
    const SwingPoint sm = swing_reference(p0, p1, 0.08, phase - h / T, T);
    EXPECT_LT(((sp.p_world_m - sm.p_world_m) / (2 * h) - s.v_world_mps).norm(), 1e-6) << phase;
    EXPECT_LT(((sp.v_world_mps - sm.v_world_mps) / (2 * h) - s.a_world_mps2).norm(), 1e-4) << phase;
  }
}

TEST(SwingTrajectory, ShapedSwingReachesItsApexEarlyAndMovesForwardLate) {
  const Vec3 p0(0.0, 0.0, 0.0), p1(0.3, -0.1, 0.17);
  const double T = 0.2, h = 0.2, d = 1e-6;
  const SwingShape shape{0.4, 0.1, 0.9};
  const SwingPoint apex = swing_reference(p0, p1, h, 0.4, T, shape);
  EXPECT_NEAR(apex.p_world_m.z(), 0.17 + h, 1e-12);
  EXPECT_NEAR(apex.v_world_mps.z(), 0.0, 1e-12);
  for (double phase : {0.0, 0.05, 0.1}) {  // lifting straight up
    const SwingPoint s = swing_reference(p0, p1, h, phase, T, shape);
    EXPECT_NEAR(s.p_world_m.x(), 0.0, 1e-12) << phase;
    EXPECT_NEAR(s.v_world_mps.x(), 0.0, 1e-12) << phase;
  }
  for (double phase : {0.9, 0.95, 1.0}) {  // coming straight down onto the foothold
    const SwingPoint s = swing_reference(p0, p1, h, phase, T, shape);
    EXPECT_NEAR(s.p_world_m.x(), 0.3, 1e-12) << phase;
    EXPECT_NEAR(s.p_world_m.y(), -0.1, 1e-12) << phase;
  }
  EXPECT_LT((swing_reference(p0, p1, h, 1.0, T, shape).p_world_m - p1).norm(), 1e-12);
  for (double phase : {0.05, 0.2, 0.35, 0.5, 0.7, 0.85, 0.95}) {
    const SwingPoint s = swing_reference(p0, p1, h, phase, T, shape);
    const SwingPoint sp = swing_reference(p0, p1, h, phase + d / T, T, shape);
    const SwingPoint sm = swing_reference(p0, p1, h, phase - d / T, T, shape);
    EXPECT_LT(((sp.p_world_m - sm.p_world_m) / (2 * d) - s.v_world_mps).norm(), 1e-6) << phase;
    EXPECT_LT(((sp.v_world_mps - sm.v_world_mps) / (2 * d) - s.a_world_mps2).norm(), 1e-3) << phase;
  }
}

}  // namespace
}  // namespace cmpc
