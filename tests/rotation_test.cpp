#include <gtest/gtest.h>

#include <random>

#include "cmpc/math/rotation.hpp"

namespace cmpc {
namespace {

TEST(Rotation, SkewIsCrossProduct) {
  const Vec3 a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((skew(a) + skew(a).transpose()).norm(), 1e-15);
}

TEST(Rotation, RpyMatchesEq8AndEigen) {
  const Vec3 rpy(0.1, -0.4, 2.5);
  const Mat3 r = rotation_from_rpy(rpy);
  const Mat3 eig = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                    Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                       .toRotationMatrix();
  EXPECT_LT((r - eig).norm(), 1e-14);
  // A positive roll lifts the left side: the body y axis gains +z in world.
  EXPECT_GT(rotation_from_rpy(Vec3(0.2, 0, 0))(2, 1), 0.0);
}

TEST(Rotation, RpyRoundTripOnRandomAngles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.1, 3.1), up(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 rpy(u(rng), up(rng), u(rng));
    const Vec3 back = rpy_from_rotation(rotation_from_rpy(rpy));
    EXPECT_LT((back - rpy).norm(), 1e-9) << rpy.transpose();
  }
}

TEST(Rotation, GimbalLockStillReproducesTheRotation) {
  const Vec3 rpy(0.3, 1.5707963267948966, 0.2);
  const Mat3 r = rotation_from_rpy(rpy);
  EXPECT_LT((rotation_from_rpy(rpy_from_rotation(r)) - r).norm(), 1e-7);
}

TEST(Rotation, EulerRateMapsAreInverse) {
  const Vec3 rpy(0.2, 0.3, -1.0);
  EXPECT_LT((euler_rate_to_omega_world(rpy) * omega_world_to_euler_rate(rpy) - Mat3::Identity()).norm(), 1e-14);
}

TEST(Rotation, EulerRateMatchesFiniteDifferenceOfR) {
  // omega_world from dR/dt R^T = [omega]_x, eq. (7), against eq. (9).
  const Vec3 rpy(0.2, -0.3, 0.7), rate(0.5, -1.1, 0.8);
  const double h = 1e-6;
  const Mat3 dr = (rotation_from_rpy(rpy + h * rate) - rotation_from_rpy(rpy - h * rate)) / (2 * h);
  const Mat3 w = dr * rotation_from_rpy(rpy).transpose();
  const Vec3 omega(w(2, 1), w(0, 2), w(1, 0));
  EXPECT_LT((omega - euler_rate_to_omega_world(rpy) * rate).norm(), 1e-8);
}

TEST(Rotation, SmallAngleApproximationsEq12Eq15) {
  const double yaw = 0.9;
  const Vec3 level(0, 0, yaw);
  EXPECT_LT((omega_world_to_euler_rate_approx(yaw) - omega_world_to_euler_rate(level)).norm(), 1e-14);
  const Mat3 I = Vec3(0.41, 2.1, 2.1).asDiagonal();
  EXPECT_LT((inertia_world_approx(yaw, I) - inertia_world(rotation_from_rpy(level), I)).norm(), 1e-14);
  // With roll and pitch the approximation differs, by a small amount.
  const Vec3 tilted(0.05, 0.05, yaw);
  const double err = (inertia_world_approx(yaw, I) - inertia_world(rotation_from_rpy(tilted), I)).norm();
  EXPECT_GT(err, 1e-4);
  EXPECT_LT(err, 0.2);
}

TEST(Rotation, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3.5), 3.5 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-3.5), -3.5 + 2 * M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace cmpc
