// The IMU complementary filter: follows a rotation from the gyro between noisy attitude samples,
// learns a constant gyro bias, dead-reckons through a lost or non-finite sample.
#include "cmpc/estimate/orientation_filter.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "cmpc/math/rotation.hpp"

namespace cmpc {
namespace {

double angle_between(const Mat3& a, const Mat3& b) { return so3_log(a.transpose() * b).norm(); }

TEST(OrientationFilter, ExpAndLogAreInverse) {
  const Vec3 w(0.3, -1.2, 2.0);
  EXPECT_LT((so3_log(so3_exp(w)) - w).norm(), 1e-12);
  EXPECT_LT((so3_exp(Vec3::Zero()) - Mat3::Identity()).norm(), 1e-15);
}

TEST(OrientationFilter, TracksARotationAndLearnsTheBias) {
  OrientationFilter f(OrientationFilterParams{});
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  const Vec3 bias(0.002, -0.001, 0.0015);
  const Vec3 w_body(0.4, -0.2, 0.8);  // constant body rate: R(t) = R0 exp(w t)
  Mat3 R = rotation_from_rpy(Vec3(0.1, -0.05, 1.0));
  double max_err_late = 0.0;
  for (int i = 0; i < 20000; ++i) {
    SensorReadings s;
    const Vec3 tilt(0.001 * n(rng), 0.001 * n(rng), 0.001 * n(rng));
    s.imu_quat_body_to_world = Quat(R * so3_exp(tilt));
    s.gyro_body_radps = w_body + bias + Vec3(0.003 * n(rng), 0.003 * n(rng), 0.003 * n(rng));
    f.update(s, 0.001);
    R = R * so3_exp(w_body * 0.001);
    if (i > 15000) max_err_late = std::max(max_err_late, angle_between(f.R_body_to_world(), R));
  }
  EXPECT_LT(max_err_late, 0.0015);  // rad, below the IMU's own 0.001 rad noise per axis
  EXPECT_LT((f.gyro_bias_radps() - bias).norm(), 0.0007);
  EXPECT_LT((f.omega_body_radps() - w_body).norm(), 0.015);
}

TEST(OrientationFilter, RejectsLostAndNonFiniteSamples) {
  OrientationFilter f(OrientationFilterParams{});
  SensorReadings s;
  s.gyro_body_radps = Vec3(0.0, 0.0, 1.0);
  ASSERT_TRUE(f.update(s, 0.001));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SensorReadings bad = s;
  bad.imu_valid = false;
  EXPECT_FALSE(f.update(bad, 0.001));
  bad = s;
  bad.imu_quat_body_to_world.coeffs() << nan, 0, 0, 1;
  EXPECT_FALSE(f.update(bad, 0.001));
  bad = s;
  bad.gyro_body_radps.x() = nan;
  EXPECT_FALSE(f.update(bad, 0.001));
  EXPECT_TRUE(f.R_body_to_world().allFinite());
  EXPECT_TRUE(f.omega_body_radps().allFinite());
  // dead-reckoned at the last good rate: ~3 ms of 1 rad/s yaw from identity, pulled back a little
  EXPECT_NEAR(rpy_from_rotation(f.R_body_to_world()).z(), 0.004, 0.0015);
}

}  // namespace
}  // namespace cmpc
