#include "cmpc/estimate/orientation_filter.hpp"

#include <algorithm>
#include <cmath>

namespace cmpc {

Mat3 so3_exp(const Vec3& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Vec3 so3_log(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

void OrientationFilter::reset() {
  initialised_ = false;
  R_body_to_world_.setIdentity();
  omega_body_radps_.setZero();
  gyro_bias_radps_.setZero();
}

bool OrientationFilter::update(const SensorReadings& s, double dt) {
  const bool quat_ok = s.imu_valid && s.imu_quat_body_to_world.coeffs().allFinite() &&
                       s.imu_quat_body_to_world.norm() > 0.5;
  const bool gyro_ok = s.imu_valid && s.gyro_body_radps.allFinite();
  if (!quat_ok || !gyro_ok) {
    // rejected: dead-reckon with the last good angular velocity
    if (initialised_) R_body_to_world_ = R_body_to_world_ * so3_exp(omega_body_radps_ * dt);
    return false;
  }
  const Mat3 R_imu = s.imu_quat_body_to_world.normalized().toRotationMatrix();
  if (!initialised_) {
    R_body_to_world_ = R_imu;
    initialised_ = true;
  }
  const Vec3 e = so3_log(R_body_to_world_.transpose() * R_imu);
  omega_body_radps_ = s.gyro_body_radps - gyro_bias_radps_;
  R_body_to_world_ = R_body_to_world_ * so3_exp((omega_body_radps_ + params_.correction_gain_per_s * e) * dt);
  // re-orthonormalise (rounding accumulates over millions of ticks)
  R_body_to_world_ = Quat(R_body_to_world_).normalized().toRotationMatrix();
  const double b = params_.max_gyro_bias_radps;
  gyro_bias_radps_ = (gyro_bias_radps_ - params_.bias_gain_per_s2 * e * dt).cwiseMax(-b).cwiseMin(b);
  return true;
}

}  // namespace cmpc
