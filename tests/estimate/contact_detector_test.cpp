// Proprioceptive contact detection (the generalized-momentum observer): its parameters (the
// threshold, the bandwidth), a tilted trunk, a swinging leg without contact, reset at lift-off,
// and a non-finite joint rate not corrupting it.
#include "cmpc/estimate/contact_detector.hpp"

#include <gtest/gtest.h>

#include <limits>

#include <Eigen/LU>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {
namespace {

class ContactDetector : public ::testing::Test {
 protected:
  void SetUp() override {
    robot = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
    compute_leg_dynamics(robot, 1, nominal_joint_angles(robot, 1), Vec3::Zero(), Vec3(0, 0, -9.81), dyn);
  }
  /// Static leg, ground force F (body frame) on the foot: tau = g - J^T F.
  Vec3 holding_torque(const Vec3& F) const { return dyn.g_Nm - dyn.J.transpose() * F; }
  RobotModel robot;
  LegDynamics dyn;
};

TEST_F(ContactDetector, ThresholdSeparatesLightAndFirmContact) {
  for (double fz : {40.0, 80.0}) {
    ContactObserver obs(ContactObserverParams{80.0, 60.0});
    obs.reset(dyn, Vec3::Zero());
    for (int i = 0; i < 100; ++i) obs.update(dyn, Vec3::Zero(), holding_torque(Vec3(0, 0, fz)), Mat3::Identity(), 0.001);
    EXPECT_EQ(obs.in_contact(), fz > 60.0) << fz;
    EXPECT_NEAR(obs.force_world_N().z(), fz, 1.0);
  }
}

TEST_F(ContactDetector, BandwidthSetsTheResponseTime) {
  // first-order response r = (1 - exp(-K t)) tau_ext: after 1/K, 63 %
  ContactObserver obs(ContactObserverParams{50.0, 60.0});
  obs.reset(dyn, Vec3::Zero());
  for (int i = 0; i < 20; ++i) obs.update(dyn, Vec3::Zero(), holding_torque(Vec3(0, 0, 100)), Mat3::Identity(), 0.001);
  EXPECT_NEAR(obs.force_world_N().z(), 63.0, 3.0);
}

TEST_F(ContactDetector, ForceIsReportedInTheWorldFrame) {
  // trunk rolled by 20 deg: a vertical world force is tilted in the body frame
  const Mat3 R = rot_x(0.35);
  const Vec3 F_world(0, 0, 120);
  ContactObserver obs(ContactObserverParams{80.0, 60.0});
  obs.reset(dyn, Vec3::Zero());
  for (int i = 0; i < 200; ++i) obs.update(dyn, Vec3::Zero(), holding_torque(R.transpose() * F_world), R, 0.001);
  EXPECT_LT((obs.force_world_N() - F_world).norm(), 1.0);
}

TEST_F(ContactDetector, ASwingingLegIsNotInContact) {
  // the leg moves freely under the exact inverse-dynamics torque of its motion
  ContactObserver obs(ContactObserverParams{80.0, 60.0});
  Vec3 q = nominal_joint_angles(robot, 1), dq(0.5, 3.0, -4.0);
  const Vec3 ddq(0.0, -20.0, 30.0);
  LegDynamics d;
  compute_leg_dynamics(robot, 1, q, dq, Vec3(0, 0, -9.81), d);
  obs.reset(d, dq);
  Vec3 tau_prev = d.M * ddq + d.c_Nm + d.g_Nm;
  double max_force = 0.0;
  for (int i = 0; i < 150; ++i) {
    dq += ddq * 0.001;
    q += dq * 0.001;
    compute_leg_dynamics(robot, 1, q, dq, Vec3(0, 0, -9.81), d);
    obs.update(d, dq, tau_prev, Mat3::Identity(), 0.001);
    tau_prev = d.M * ddq + d.c_Nm + d.g_Nm;
    max_force = std::max(max_force, obs.force_world_N().norm());
  }
  EXPECT_FALSE(obs.in_contact());
  EXPECT_LT(max_force, 20.0);  // discretisation only, well under the 60 N threshold
}

TEST_F(ContactDetector, InFlightTheMeasuredGravityReadsNoGroundForce) {
  // trunk and leg fall together, the leg held still with no torque: the nominal g reads the
  // leg's weight as ground force (up); minus the measured specific force (0 in free fall) reads 0
  const Vec3 q = nominal_joint_angles(robot, 1);
  double leg_mass_kg = 0.0;
  for (const Inertial& link : robot.link_inertial[1]) leg_mass_kg += link.mass_kg;
  ContactObserver nominal(ContactObserverParams{80.0, 60.0}), measured(ContactObserverParams{80.0, 60.0});
  nominal.reset(dyn, Vec3::Zero());
  measured.reset(dyn, Vec3::Zero());
  const Vec3 specific_force_body(0, 0, 0);  // free fall
  const Vec3 g_measured_Nm = gravity_torques_Nm(robot, 1, q, -specific_force_body);
  for (int i = 0; i < 200; ++i) {
    nominal.update(dyn, Vec3::Zero(), Vec3::Zero(), Mat3::Identity(), 0.001);
    measured.update(dyn, g_measured_Nm, Vec3::Zero(), Vec3::Zero(), Mat3::Identity(), 0.001);
  }
  const Vec3 weight_read_N = dyn.J.transpose().fullPivLu().solve(dyn.g_Nm);  // J^-T g
  EXPECT_LT((nominal.force_world_N() - weight_read_N).norm(), 0.01 * weight_read_N.norm());
  EXPECT_GT(weight_read_N.norm(), 0.1 * leg_mass_kg * 9.81);
  EXPECT_LT(measured.force_world_N().norm(), 1e-6);
  // at rest the accelerometer reads +g up: the measured gravity is the nominal one
  EXPECT_LT((gravity_torques_Nm(robot, 1, q, -Vec3(0, 0, 9.81)) - dyn.g_Nm).norm(), 1e-9);
}

TEST_F(ContactDetector, ResetAndNonFiniteRatesClearTheEstimate) {
  ContactObserver obs(ContactObserverParams{80.0, 60.0});
  obs.reset(dyn, Vec3::Zero());
  for (int i = 0; i < 100; ++i) obs.update(dyn, Vec3::Zero(), holding_torque(Vec3(0, 0, 150)), Mat3::Identity(), 0.001);
  ASSERT_TRUE(obs.in_contact());
  const Vec3 bad(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  obs.update(dyn, bad, holding_torque(Vec3(0, 0, 150)), Mat3::Identity(), 0.001);
  EXPECT_TRUE(obs.force_world_N().allFinite());
  EXPECT_TRUE(obs.residual_Nm().allFinite());
  for (int i = 0; i < 100; ++i) obs.update(dyn, Vec3::Zero(), holding_torque(Vec3(0, 0, 150)), Mat3::Identity(), 0.001);
  EXPECT_NEAR(obs.force_world_N().z(), 150.0, 1.0);  // recovers
  obs.reset(dyn, Vec3::Zero());  // lift-off
  EXPECT_FALSE(obs.in_contact());
}

}  // namespace
}  // namespace cmpc
