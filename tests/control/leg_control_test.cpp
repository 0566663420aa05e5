#include <gtest/gtest.h>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/contact_state.hpp"
#include "cmpc/control/leg_control.hpp"
#include "cmpc/estimate/contact_detector.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {
namespace {

TEST(LegControl, Eq3GainsScaleWithApparentMass) {
  Mat3 lambda = Vec3(1.5, 3.0, 0.8).asDiagonal();
  const SwingGains gains{2 * M_PI * 10.0, 0.8};
  Vec3 kp, kd;
  swing_gains_eq3(lambda, gains, kp, kd);
  const double w2 = gains.natural_frequency_radps * gains.natural_frequency_radps;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(kp[i], w2 * lambda(i, i), 1e-9);  // Kp_ii = omega^2 Lambda_ii
    EXPECT_NEAR(kd[i], 2 * 0.8 * gains.natural_frequency_radps * lambda(i, i), 1e-9);
  }
  // Twice the apparent mass, twice the gain: the natural frequency kp/m stays the same.
  lambda *= 2.0;
  Vec3 kp2, kd2;
  swing_gains_eq3(lambda, gains, kp2, kd2);
  EXPECT_NEAR(kp2[1] / lambda(1, 1), kp[1] / (lambda(1, 1) / 2.0), 1e-9);
}

TEST(LegControl, StanceTorquePushesTheGroundWithMinusF) {
  const RobotModel robot = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  LegDynamics dyn;
  compute_leg_dynamics(robot, 1, nominal_joint_angles(robot, 1), Vec3::Zero(), Vec3(0, 0, -9.81), dyn);
  const Vec3 f_world(10.0, -5.0, 120.0);
  const Vec3 tau = stance_leg_torque(dyn, Mat3::Identity(), f_world);
  // J^T F = tau  <=>  the foot applies F = J^-T tau to the ground; it must be -f.
  const Vec3 applied = dyn.J.transpose().inverse() * tau;
  EXPECT_LT((applied + f_world).norm(), 1e-9);
}

TEST(LegControl, SwingTorqueAtTheReferenceIsTheFeedForward) {
  const RobotModel robot = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  LegDynamics dyn;
  compute_leg_dynamics(robot, 0, nominal_joint_angles(robot, 0), Vec3(0.5, -1.0, 2.0), Vec3(0, 0, -9.81), dyn);
  const Vec3 a_ref(1.0, 0.0, -2.0);
  const Vec3 tau = swing_leg_torque(dyn, dyn.p_foot_body_m, dyn.v_foot_body_mps, a_ref, SwingGains{});
  const Vec3 ff = dyn.J.transpose() * dyn.Lambda * (a_ref - dyn.Jdot_qdot) + dyn.c_Nm + dyn.g_Nm;  // eq. (2)
  EXPECT_LT((tau - ff).norm(), 1e-9);
}

TEST(ContactObserver, EstimatesAGroundForceFromTorquesAlone) {
  const RobotModel robot = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  LegDynamics dyn;
  compute_leg_dynamics(robot, 2, nominal_joint_angles(robot, 2), Vec3::Zero(), Vec3(0, 0, -9.81), dyn);
  ContactObserver obs(ContactObserverParams{80.0, 60.0});
  obs.reset(dyn, Vec3::Zero());
  // A static leg held by tau while the ground pushes up with F: tau + J^T F = g.
  const Vec3 F(0.0, 0.0, 150.0);
  const Vec3 tau = dyn.g_Nm - dyn.J.transpose() * F;
  for (int i = 0; i < 200; ++i) obs.update(dyn, Vec3::Zero(), tau, Mat3::Identity(), 0.001);
  EXPECT_LT((obs.force_world_N() - F).norm(), 1.0);
  EXPECT_TRUE(obs.in_contact());
  ContactObserver free_leg(ContactObserverParams{80.0, 60.0});
  free_leg.reset(dyn, Vec3::Zero());
  for (int i = 0; i < 200; ++i) free_leg.update(dyn, Vec3::Zero(), dyn.g_Nm, Mat3::Identity(), 0.001);
  EXPECT_FALSE(free_leg.in_contact());
  EXPECT_LT(free_leg.force_world_N().norm(), 1e-6);
}

TEST(ContactState, EarlyTouchdownSwitchesToStanceAtOnce) {
  ContactStateParams p;
  LegContactState s;
  ContactObservation o;
  o.scheduled_stance = false;
  o.phase = 0.0;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kLiftOff);
  EXPECT_FALSE(s.contact);
  o.phase = 0.3;
  o.force_contact = true;  // too early in the swing: a bump, ignored
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kNone);
  EXPECT_FALSE(s.contact);
  o.phase = 0.7;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kEarlyTouchdown);
  EXPECT_TRUE(s.contact);
  o.phase = 0.8;  // stays down for the rest of the scheduled swing
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kNone);
  EXPECT_TRUE(s.contact);
  o.scheduled_stance = true;
  o.phase = 0.1;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kNone);
  o.scheduled_stance = false;  // next scheduled lift-off
  o.phase = 0.0;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kLiftOff);
}

TEST(ContactState, LateFootKeepsReachingUntilContact) {
  ContactStateParams p;
  LegContactState s;
  s.contact = false;
  ContactObservation o;
  o.scheduled_stance = true;
  o.phase = 0.0;
  for (int i = 0; i < 50; ++i) EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kNone);
  EXPECT_FALSE(s.contact);
  EXPECT_NEAR(s.late_reach_m, 50 * 0.001 * p.late_reach_speed_mps, 1e-12);
  o.force_contact = true;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kLateTouchdown);
  EXPECT_TRUE(s.contact);
  EXPECT_TRUE(s.touchdown_detected);
}

TEST(ContactState, StanceFootPushingOnNothingIsNotDown) {
  ContactStateParams p;
  LegContactState s;  // in contact, early touch-down in the air
  s.touchdown_detected = true;
  ContactObservation o;
  o.scheduled_stance = false;
  o.phase = 0.7;
  o.ground_force_missing = true;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kLostContact);
  EXPECT_FALSE(s.contact);
  EXPECT_FALSE(s.touchdown_detected);
  o.ground_force_missing = false;
  o.force_contact = true;  // lands for real later in the swing
  o.phase = 0.8;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kEarlyTouchdown);
  o.scheduled_stance = true;  // slides off an edge in stance: reaches down again
  o.force_contact = false;
  o.ground_force_missing = true;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kLostContact);
  o.ground_force_missing = false;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kNone);
  EXPECT_GT(s.late_reach_m, 0.0);
}

TEST(ContactState, HeldUpLegNeverLands) {
  ContactStateParams p;
  LegContactState s;
  s.contact = false;
  ContactObservation o;
  o.scheduled_stance = false;
  o.phase = 0.9;
  o.leg_can_land = false;
  o.force_contact = true;
  EXPECT_EQ(update_contact_state(p, o, 0.001, s), ContactEvent::kNone);
  EXPECT_FALSE(s.contact);
}

}  // namespace
}  // namespace cmpc
