// Teleoperation: keys and gamepad to the operator's command and the viewer's key bindings
// (src/app/teleop.hpp). No window needed.
#include "app/teleop.hpp"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace cmpc::app {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

OperatorCommand standing() {
  OperatorCommand c;
  c.body_height_m = 0.45;
  return c;
}

Envelope test_envelope() {
  Envelope env;
  env.file = "test";
  GaitEnvelope& stand = env.gaits[static_cast<int>(GaitId::kStand)];
  stand.listed = true;
  stand.body_height_min_m = 0.40;
  stand.body_height_max_m = 0.48;
  GaitEnvelope& trot = env.gaits[static_cast<int>(GaitId::kTrot)];
  trot.listed = true;
  trot.vx_min_mps = -1.5;
  trot.vx_max_mps = 2.5;
  trot.vy_max_mps = 1.25;
  trot.yaw_rate_max_dps = 240;
  trot.body_height_min_m = 0.375;
  trot.body_height_max_m = 0.5;
  return env;  // no other gait listed
}

TEST(Teleop, TheEnvelopeSetsTheLimitsOfTheCommandedGait) {
  const Envelope env = test_envelope();
  const TeleopLimits base;
  const TeleopLimits trot = envelope_limits(base, env, GaitId::kTrot, GaitId::kTrot);
  EXPECT_EQ(trot.max_vx_mps, 2.5);
  EXPECT_EQ(trot.min_vx_mps, -1.5);
  EXPECT_EQ(trot.max_vy_mps, 1.25);
  EXPECT_EQ(trot.max_yaw_rate_dps, 240);
  EXPECT_EQ(trot.min_height_m, 0.375);
  EXPECT_EQ(trot.vx_step_mps, base.vx_step_mps);
  const TeleopLimits stand = envelope_limits(base, env, GaitId::kStand, GaitId::kTrot);
  EXPECT_EQ(stand.max_vx_mps, 2.5);  // a stand command's velocities step in trot
  EXPECT_EQ(stand.max_height_m, 0.48);
  const TeleopLimits bound = envelope_limits(base, env, GaitId::kBound, GaitId::kTrot);  // not listed
  EXPECT_EQ(bound.max_vx_mps, base.max_vx_mps);
  EXPECT_EQ(envelope_limits(base, Envelope{}, GaitId::kTrot, GaitId::kTrot).max_vx_mps, base.max_vx_mps);

  // full stick forward reaches the envelope's limit, keys clamp at it
  Teleop t(standing(), base, &env, GaitId::kTrot);
  t.apply(TeleopAction::kSelectGait, GaitId::kTrot);
  GamepadState pad{};
  pad.axes[GamepadState::kLeftY] = -1.0;
  t.apply_gamepad(pad);
  EXPECT_NEAR(t.command().vx_mps, 2.5, 1e-12);
  pad.axes[GamepadState::kLeftY] = 1.0;
  t.apply_gamepad(pad);
  EXPECT_NEAR(t.command().vx_mps, -1.5, 1e-12);
  pad.axes[GamepadState::kLeftY] = 0.0;
  t.apply_gamepad(pad);
  for (int i = 0; i < 100; ++i) t.apply(TeleopAction::kFaster);
  EXPECT_NEAR(t.command().vx_mps, 2.5, 1e-12);
  for (int i = 0; i < 100; ++i) t.apply(TeleopAction::kLower);
  EXPECT_NEAR(t.command().body_height_m, 0.375, 1e-12);
}

TEST(Teleop, KeysStepTheVelocitiesAndClampThem) {
  Teleop t(standing());
  EXPECT_FALSE(t.engaged());
  for (int i = 0; i < 5; ++i) t.apply(TeleopAction::kFaster);
  EXPECT_TRUE(t.engaged());
  EXPECT_NEAR(t.command().vx_mps, 0.5, 1e-12);
  for (int i = 0; i < 5; ++i) t.apply(TeleopAction::kSlower);
  EXPECT_EQ(t.command().vx_mps, 0.0);  // snapped to the step grid: exactly zero
  for (int i = 0; i < 100; ++i) t.apply(TeleopAction::kFaster);
  EXPECT_NEAR(t.command().vx_mps, TeleopLimits{}.max_vx_mps, 1e-12);
  t.apply(TeleopAction::kLeft);
  EXPECT_NEAR(t.command().vy_mps, 0.1, 1e-12);
  t.apply(TeleopAction::kRight);
  t.apply(TeleopAction::kRight);
  EXPECT_NEAR(t.command().vy_mps, -0.1, 1e-12);
  t.apply(TeleopAction::kTurnLeft);
  EXPECT_NEAR(t.command().yaw_rate_radps, 15 * kDeg, 1e-12);
  for (int i = 0; i < 100; ++i) t.apply(TeleopAction::kTurnRight);
  EXPECT_NEAR(t.command().yaw_rate_radps, -120 * kDeg, 1e-12);
  t.apply(TeleopAction::kHigher);
  EXPECT_NEAR(t.command().body_height_m, 0.47, 1e-12);
  for (int i = 0; i < 100; ++i) t.apply(TeleopAction::kLower);
  EXPECT_NEAR(t.command().body_height_m, TeleopLimits{}.min_height_m, 1e-12);
}

TEST(Teleop, StandAndStop) {
  Teleop t(standing());
  t.apply(TeleopAction::kSelectGait, GaitId::kTrot);
  t.apply(TeleopAction::kFaster);
  t.apply(TeleopAction::kTurnLeft);
  t.apply(TeleopAction::kStop);
  EXPECT_EQ(t.command().gait, GaitId::kTrot);
  EXPECT_EQ(t.command().vx_mps, 0.0);
  EXPECT_EQ(t.command().yaw_rate_radps, 0.0);
  t.apply(TeleopAction::kFaster);
  t.apply(TeleopAction::kStand);
  EXPECT_EQ(t.command().gait, GaitId::kStand);
  EXPECT_EQ(t.command().vx_mps, 0.0);
}

TEST(Teleop, GaitsCycleThroughEveryGait) {
  Teleop t(standing());
  std::set<GaitId> seen;
  for (int i = 0; i < kNumGaits; ++i) {
    seen.insert(t.command().gait);
    t.apply(TeleopAction::kNextGait);
  }
  EXPECT_EQ(static_cast<int>(seen.size()), kNumGaits);
  EXPECT_EQ(t.command().gait, GaitId::kStand);  // wrapped around
  t.apply(TeleopAction::kPreviousGait);
  EXPECT_EQ(t.command().gait, GaitId::kThreeLeg);
}

TEST(Teleop, FollowsTheScenarioUntilEngaged) {
  Teleop t(standing());
  OperatorCommand scheduled = standing();
  scheduled.gait = GaitId::kTrot;
  scheduled.vx_mps = 0.7;
  t.follow(scheduled);
  EXPECT_EQ(t.command().gait, GaitId::kTrot);
  EXPECT_DOUBLE_EQ(t.command().vx_mps, 0.7);
  t.apply(TeleopAction::kFaster);  // takes over from the scheduled command
  EXPECT_NEAR(t.command().vx_mps, 0.8, 1e-12);
  scheduled.vx_mps = 0.0;
  t.follow(scheduled);
  EXPECT_NEAR(t.command().vx_mps, 0.8, 1e-12);
}

TEST(Teleop, OnlyCommandChangesTakeOverFromTheScenario) {
  Teleop t(standing());
  for (TeleopAction a : {TeleopAction::kToggleHelp, TeleopAction::kToggleDecorations, TeleopAction::kPush,
                         TeleopAction::kPause, TeleopAction::kPause})
    t.apply(a);
  EXPECT_FALSE(t.engaged());
  OperatorCommand scheduled = standing();
  scheduled.gait = GaitId::kTrot;
  t.follow(scheduled);
  EXPECT_EQ(t.command().gait, GaitId::kTrot);
  t.apply(TeleopAction::kSelectGait, GaitId::kPace);
  EXPECT_TRUE(t.engaged());
}

TEST(Teleop, RequestsAreReadOnce) {
  Teleop t(standing());
  t.apply(TeleopAction::kPush);
  t.apply(TeleopAction::kReset);
  t.apply(TeleopAction::kPause);
  EXPECT_TRUE(t.paused());
  t.apply(TeleopAction::kPause);
  EXPECT_FALSE(t.paused());
  const TeleopRequests r = t.take_requests();
  EXPECT_TRUE(r.push);
  EXPECT_TRUE(r.reset);
  EXPECT_FALSE(r.quit);
  const TeleopRequests again = t.take_requests();
  EXPECT_FALSE(again.push || again.reset);
}

TEST(Teleop, GamepadSticksWithADeadZone) {
  Teleop t(standing());
  GamepadState pad;
  pad.axes[GamepadState::kLeftY] = 0.05f;  // inside the dead zone: nothing happens
  t.apply_gamepad(pad);
  EXPECT_FALSE(t.engaged());
  pad.axes[GamepadState::kLeftY] = -1.0f;  // full up: full forward speed
  pad.axes[GamepadState::kLeftX] = 1.0f;   // full right: full speed to the right
  pad.axes[GamepadState::kRightX] = -1.0f; // full left: turn left
  t.apply_gamepad(pad);
  EXPECT_NEAR(t.command().vx_mps, TeleopLimits{}.max_vx_mps, 1e-9);
  EXPECT_NEAR(t.command().vy_mps, -TeleopLimits{}.max_vy_mps, 1e-9);
  EXPECT_NEAR(t.command().yaw_rate_radps, TeleopLimits{}.max_yaw_rate_dps * kDeg, 1e-9);
  pad.axes[GamepadState::kLeftY] = 1.0f;   // full down: the backward limit
  t.apply_gamepad(pad);
  EXPECT_NEAR(t.command().vx_mps, TeleopLimits{}.min_vx_mps, 1e-9);
  pad.axes = {};                            // released: the velocities return to zero
  t.apply_gamepad(pad);
  EXPECT_EQ(t.command().vx_mps, 0.0);
  EXPECT_EQ(t.command().yaw_rate_radps, 0.0);
  t.apply(TeleopAction::kFaster);           // keys still work with a centred gamepad connected
  t.apply_gamepad(pad);
  EXPECT_NEAR(t.command().vx_mps, 0.1, 1e-12);
  pad.axes[GamepadState::kRightY] = -1.0f;  // right stick up: higher
  t.apply_gamepad(pad);
  EXPECT_NEAR(t.command().body_height_m, 0.45 + 0.08, 1e-9);
  EXPECT_NEAR(apply_dead_zone(0.56, 0.12), 0.5, 1e-12);
}

TEST(Teleop, GamepadButtonsAreEdgeTriggered) {
  Teleop t(standing());
  GamepadState pad;
  pad.buttons[GamepadState::kA] = 1;
  t.apply_gamepad(pad);
  EXPECT_EQ(t.command().gait, GaitId::kTrot);
  pad.buttons[GamepadState::kA] = 0;
  pad.buttons[GamepadState::kRightBumper] = 1;
  t.apply_gamepad(pad);
  t.apply_gamepad(pad);  // held: one step only
  EXPECT_EQ(t.command().gait, GaitId::kFlyingTrot);
  pad.buttons[GamepadState::kRightBumper] = 0;
  pad.buttons[GamepadState::kB] = 1;
  t.apply_gamepad(pad);
  EXPECT_EQ(t.command().gait, GaitId::kStand);
  pad.buttons[GamepadState::kStart] = 1;
  t.apply_gamepad(pad);
  EXPECT_TRUE(t.paused());
}

TEST(ViewerKeys, EveryGaitHasANumberKey) {
  for (int g = 0; g < kNumGaits; ++g) {
    const auto b = binding_for_key(GLFW_KEY_0 + g, 0, false);
    ASSERT_TRUE(b) << "no binding for key " << g;
    EXPECT_EQ(b->action, TeleopAction::kSelectGait);
    EXPECT_EQ(b->gait, static_cast<GaitId>(g));
  }
}

TEST(ViewerKeys, BindingsAndRepeats) {
  EXPECT_EQ(binding_for_key(GLFW_KEY_UP, 0, false)->action, TeleopAction::kFaster);
  EXPECT_EQ(binding_for_key(GLFW_KEY_W, 0, true)->action, TeleopAction::kFaster);  // held: repeats
  EXPECT_FALSE(binding_for_key(GLFW_KEY_1, 0, true));  // a held gait key does not repeat
  EXPECT_EQ(binding_for_key(GLFW_KEY_G, 0, false)->action, TeleopAction::kNextGait);
  EXPECT_EQ(binding_for_key(GLFW_KEY_G, GLFW_MOD_SHIFT, false)->action, TeleopAction::kPreviousGait);
  EXPECT_EQ(binding_for_key(GLFW_KEY_SPACE, 0, false)->action, TeleopAction::kPause);
  EXPECT_EQ(binding_for_key(GLFW_KEY_BACKSPACE, 0, false)->action, TeleopAction::kReset);
  EXPECT_EQ(binding_for_key(GLFW_KEY_P, 0, false)->action, TeleopAction::kPush);
  EXPECT_EQ(binding_for_key(GLFW_KEY_X, 0, false)->action, TeleopAction::kStand);
  EXPECT_FALSE(binding_for_key(GLFW_KEY_F12, 0, false));
  // every action a key can trigger appears in the help
  const std::string help = key_help_text();
  for (const char* word : {"forward", "lateral", "yaw rate", "body height", "gait", "stand", "push", "pause",
                           "reset", "quit", "three_leg"})
    EXPECT_NE(help.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace cmpc::app
