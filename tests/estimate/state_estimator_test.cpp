// The proprioceptive state estimator on synthetic sensors: a trunk moving at a known constant
// velocity over feet fixed in the world (joint angles from inverse kinematics, joint rates from
// the Jacobian), an IMU with the robot file's noise and bias. Checks: a still robot does not
// drift, a constant velocity is recovered through trot-like foot changes, lost or non-finite
// samples are rejected without corrupting the estimate, the configuration section loads.
#include "cmpc/estimate/state_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/control/controller_config.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {
namespace {

constexpr double kDt = 0.001;

RobotModel test_robot() {
  RobotModel r = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  r.foot_radius_m = 0.0;  // point feet: the synthetic feet do not roll
  return r;
}

/// Generates the sensors of a trunk at p0 + v t (yaw `yaw_rad`, level) standing on feet fixed in
/// the world, with white noise and biases of robot.sensors scaled by `noise`.
class SyntheticRobot {
 public:
  SyntheticRobot(const RobotModel& robot, const Vec3& p0, const Vec3& v, double yaw_rad, double noise, unsigned seed)
      : robot_(robot), p0_(p0), v_(v), R_(rot_z(yaw_rad)), noise_(noise), rng_(seed) {
    for (int leg = 0; leg < kNumLegs; ++leg) feet_[leg] = p0 + R_ * robot.p_foot_nominal_body_m[leg];
  }
  Vec3 p(double t) const { return p0_ + v_ * t; }
  /// Feet in swing (trot: legs 0, 3 or 1, 2) move along with the body; they land at the nominal
  /// stance when their swing ends.
  EstimatorContacts contacts(double t, bool trot) const {
    EstimatorContacts c;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double cycle = std::fmod(t, 0.3);
      const bool pair_a = leg == 0 || leg == 3;
      const bool stance = !trot || (pair_a ? cycle < 0.15 : cycle >= 0.15);
      c[leg] = {stance, stance, trot ? 0.15 - std::fmod(cycle, 0.15) : 1.0};
    }
    return c;
  }
  void step_feet(double t, const EstimatorContacts& c) {
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (!c[leg].contact) feet_[leg] = p(t) + R_ * robot_.p_foot_nominal_body_m[leg];
  }
  SensorReadings sensors(double t) {
    const SensorNoiseParams& n = robot_.sensors;
    SensorReadings s;
    s.t_s = t;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 p_b = R_.transpose() * (feet_[leg] - p(t));
      Vec3 q;
      inverse_kinematics(robot_, leg, p_b, q);
      const Mat3 J = foot_jacobian_body(robot_, leg, q);
      const Vec3 dq = J.lu().solve(R_.transpose() * -v_);  // foot fixed: v_foot_body = -R^T v
      for (int j = 0; j < 3; ++j) {
        s.q_rad[3 * leg + j] = q[j] + gauss(n.encoder_position_noise_rad);
        s.dq_radps[3 * leg + j] = dq[j] + gauss(n.encoder_velocity_noise_radps);
      }
    }
    const Vec3 tilt(gauss(n.orientation_noise_rad), gauss(n.orientation_noise_rad), gauss(n.orientation_noise_rad));
    s.imu_quat_body_to_world = Quat(R_ * Eigen::AngleAxisd(tilt.norm(), tilt.norm() > 0 ? Vec3(tilt.normalized()) : Vec3::UnitX()));
    for (int k = 0; k < 3; ++k) {
      s.gyro_body_radps[k] = noise_ * n.gyro_bias_radps[k] + gauss(n.gyro_noise_radps);
      s.accel_body_mps2[k] = noise_ * n.accel_bias_mps2[k] + gauss(n.accel_noise_mps2);
    }
    s.accel_body_mps2 += R_.transpose() * Vec3(0.0, 0.0, robot_.gravity_mps2);  // specific force at constant v
    return s;
  }

 private:
  double gauss(double sigma) { return noise_ * sigma * normal_(rng_); }
  RobotModel robot_;
  Vec3 p0_, v_;
  Mat3 R_;
  double noise_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_;
  std::array<Vec3, kNumLegs> feet_{};
};

struct RunErrors {
  Vec3 p_err = Vec3::Zero();   ///< at the end
  double v_err_max = 0.0;      ///< after the first second
};

/// Runs `seconds` of the synthetic robot through the estimator; `corrupt(tick, sensors)` may
/// damage samples.
template <typename Corrupt>
RunErrors run(const Vec3& v, bool trot, double seconds, double noise, Corrupt corrupt, StateEstimator* out = nullptr) {
  const RobotModel robot = test_robot();
  const Vec3 p0(0.0, 0.0, -robot.p_foot_nominal_body_m[0].z());  // point feet on z = 0
  SyntheticRobot sim(robot, p0, v, 0.3, noise, 7);
  StateEstimator est(robot, load_controller_config(std::string(CMPC_SOURCE_DIR) + "/config").estimator);
  RunErrors e;
  const long ticks = std::lround(seconds / kDt);
  for (long i = 0; i < ticks; ++i) {
    const double t = i * kDt;
    const EstimatorContacts c = sim.contacts(t, trot);
    sim.step_feet(t, c);
    SensorReadings s = sim.sensors(t);
    corrupt(i, s);
    const BodyState& b = est.update(s, c, kDt);
    EXPECT_TRUE(b.p_world_m.allFinite() && b.v_world_mps.allFinite() && b.R_body_to_world.allFinite()) << "tick " << i;
    if (t > 1.0) e.v_err_max = std::max(e.v_err_max, (b.v_world_mps - v).norm());
    e.p_err = b.p_world_m - sim.p(t);
  }
  if (out) *out = est;
  return e;
}

auto no_corruption = [](long, SensorReadings&) {};

TEST(StateEstimator, StillRobotDoesNotDrift) {
  const RunErrors e = run(Vec3::Zero(), false, 20.0, 1.0, no_corruption);
  EXPECT_LT(e.p_err.norm(), 0.005) << e.p_err.transpose();  // 20 s with accelerometer and gyro bias
  EXPECT_LT(e.v_err_max, 0.01);
}

TEST(StateEstimator, RecoversAConstantVelocityThroughFootChanges) {
  const Vec3 v(0.8, -0.3, 0.0);
  const RunErrors e = run(v, true, 6.0, 1.0, no_corruption);
  EXPECT_LT(e.v_err_max, 0.03);
  EXPECT_LT(e.p_err.norm(), 0.05) << e.p_err.transpose();  // over 5 m walked
  EXPECT_LT(std::abs(e.p_err.z()), 0.01);
}

TEST(StateEstimator, LearnsTheGyroBias) {
  const RobotModel robot = test_robot();
  StateEstimator est(robot, EstimatorParams{});
  run(Vec3::Zero(), false, 20.0, 1.0, no_corruption, &est);
  EXPECT_LT((est.orientation().gyro_bias_radps() - robot.sensors.gyro_bias_radps).norm(), 0.0007);
}

TEST(StateEstimator, RejectsDroppedAndNonFiniteSamples) {
  const Vec3 v(0.5, 0.2, 0.0);
  const RunErrors clean = run(v, true, 4.0, 1.0, no_corruption);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StateEstimator est(test_robot(), EstimatorParams{});
  const RunErrors damaged = run(v, true, 4.0, 1.0, [&](long i, SensorReadings& s) {
    if (i % 97 == 0) s.imu_valid = false;                      // lost IMU samples
    if (i % 101 == 0) s.accel_body_mps2.x() = nan;             // a NaN accelerometer axis
    if (i % 103 == 0) s.imu_quat_body_to_world.coeffs()[0] = nan;
    if (i % 107 == 0) s.gyro_body_radps.z() = std::numeric_limits<double>::infinity();
    if (i % 109 == 0) s.q_rad[4] = nan;                        // one leg's encoder
    if (i % 113 == 0) s.dq_radps[9] = nan;
    if (i >= 2000 && i < 2050) s.imu_valid = false;            // a 50 ms IMU outage
  }, &est);
  EXPECT_LT(damaged.v_err_max, clean.v_err_max + 0.02);
  EXPECT_LT((damaged.p_err - clean.p_err).norm(), 0.01);
  EXPECT_GT(est.rejected_imu_samples(), 50);
  EXPECT_GT(est.rejected_leg_samples(), 50);
}

TEST(StateEstimator, WaitsForAValidImuSample) {
  const RobotModel robot = test_robot();
  StateEstimator est(robot, EstimatorParams{});
  SensorReadings s;
  s.imu_valid = false;
  const EstimatorContacts c{};
  est.update(s, c, kDt);
  EXPECT_FALSE(est.kalman().initialised());
  EXPECT_TRUE(est.state().p_world_m.allFinite());
}

TEST(EstimatorParams, ConfigSectionLoadsAndRejectsBadKeys) {
  const std::string dir = std::string(CMPC_SOURCE_DIR) + "/config";
  const EstimatorParams p = load_controller_config(dir).estimator;
  EXPECT_GT(p.kalman.vertical_settle_s, p.kalman.touchdown_ramp_s);
  auto field_of = [&](const std::string& key, const std::string& value) {
    try {
      load_controller_config(dir, {{key, value}});
    } catch (const YamlError& e) {
      return e.field() + ": " + e.problem();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of("estimator.kalman.bogus", "1").rfind("estimator.kalman.bogus: unknown key; expected one of: ", 0), 0u);
  EXPECT_EQ(field_of("estimator.kalman.touchdown_ramp_s", "-1"), "estimator.kalman.touchdown_ramp_s: expected a number > 0 (s), got -1");
  EXPECT_EQ(field_of("estimator.orientation.correction_gain_per_s", "abc"),
            "estimator.orientation.correction_gain_per_s: expected a number, got 'abc'");
}

}  // namespace
}  // namespace cmpc
