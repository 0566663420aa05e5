#pragma once
// Trunk orientation and angular velocity from the IMU: a complementary filter on SO(3) with a
// gyro-bias integrator (Mahony et al., "Nonlinear complementary filters on the special
// orthogonal group", IEEE TAC 2008, the explicit form with the attitude measurement given).
//
// Inputs per 1 kHz tick: the IMU's own orientation estimate R_imu (quaternion, white noise), the
// gyro w_gyro (body frame, white noise + constant bias b). State: R (body -> world), b_hat.
//   e      = Log(R^T R_imu)                          attitude error, body frame (rad)
//   w_body = w_gyro - b_hat                          the angular velocity reported
//   R     <- R Exp((w_body + k_p e) dt)              gyro-integrated, pulled towards R_imu
//   b_hat <- clamp(b_hat - k_i e dt, +-b_max)         the bias integrator
// Error dynamics: s^2 + k_p s + k_i, i.e. attitude noise is low-passed at ~k_p and the bias
// converges with time constant ~k_p / k_i (4 s with the defaults).
// A dropped sample (imu_valid false) or a non-finite quaternion/gyro is rejected: the attitude
// is propagated with the last good bias-corrected gyro (or held, if there is none).
// No allocation, exceptions or I/O in update().
#include "cmpc/common/robot_io.hpp"
#include "cmpc/estimate/estimator_params.hpp"
#include "cmpc/math/types.hpp"

namespace cmpc {

class OrientationFilter {
 public:
  explicit OrientationFilter(const OrientationFilterParams& params = {}) : params_(params) {}

  /// Forget everything; the next valid sample initialises R from the IMU quaternion.
  void reset();
  /// One tick. Returns false when the sample was rejected (then the state was propagated).
  bool update(const SensorReadings& sensors, double dt_s);

  bool initialised() const { return initialised_; }
  const Mat3& R_body_to_world() const { return R_body_to_world_; }
  /// Bias-corrected angular velocity, body frame.
  const Vec3& omega_body_radps() const { return omega_body_radps_; }
  Vec3 omega_world_radps() const { return R_body_to_world_ * omega_body_radps_; }
  const Vec3& gyro_bias_radps() const { return gyro_bias_radps_; }

 private:
  OrientationFilterParams params_;
  bool initialised_ = false;
  Mat3 R_body_to_world_ = Mat3::Identity();
  Vec3 omega_body_radps_ = Vec3::Zero();
  Vec3 gyro_bias_radps_ = Vec3::Zero();
};

/// Exp map of SO(3): the rotation about `rotation_vector` by its norm (rad).
Mat3 so3_exp(const Vec3& rotation_vector);
/// Log map of SO(3): the rotation vector of R (angle in [0, pi]).
Vec3 so3_log(const Mat3& R);

}  // namespace cmpc
