// The operating envelope (src/cmpc/control/envelope.hpp) and the transition guard's rule 0: the
// ellipsoid clamp against its definition, the friction scale, the height range, a gait the
// envelope does not list refused, a stand command's velocities bounded by the stepping gait's.
#include <gtest/gtest.h>

#include <cmath>

#include "cmpc/control/envelope.hpp"
#include "cmpc/control/transition_guard.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc {
namespace {

GaitEnvelope trot_envelope() {
  GaitEnvelope e;
  e.listed = true;
  e.vx_min_mps = -1.0;
  e.vx_max_mps = 2.5;
  e.vy_max_mps = 1.0;
  e.yaw_rate_max_dps = 240.0;
  e.body_height_min_m = 0.40;
  e.body_height_max_m = 0.50;
  return e;
}

const GaitTable kGaits{};  // every gait for any ground (max_tilt_deg 90)

OperatorCommand command(GaitId gait, double vx, double vy, double yaw_rate_dps, double height_m = 0.45) {
  OperatorCommand c;
  c.gait = gait;
  c.vx_mps = vx;
  c.vy_mps = vy;
  c.yaw_rate_radps = yaw_rate_dps * kDegToRad;
  c.body_height_m = height_m;
  return c;
}

double ellipsoid_norm(const GaitEnvelope& e, double s, const OperatorCommand& c) {
  const double ax = c.vx_mps >= 0 ? e.vx_max_mps : -e.vx_min_mps;
  return std::hypot(c.vx_mps / (s * ax), c.vy_mps / (s * e.vy_max_mps),
                    c.yaw_rate_radps / (s * e.yaw_rate_max_dps * kDegToRad));
}

TEST(Envelope, CommandsInsideAreKept) {
  const GaitEnvelope e = trot_envelope();
  for (const OperatorCommand& c : {command(GaitId::kTrot, 2.5, 0, 0), command(GaitId::kTrot, -1.0, 0, 0),
                                   command(GaitId::kTrot, 1.0, 0.5, 100), command(GaitId::kTrot, 0, 0, -240, 0.4)}) {
    const OperatorCommand k = clamp_to_envelope(e, 1.0, c);
    EXPECT_EQ(k.vx_mps, c.vx_mps);
    EXPECT_EQ(k.vy_mps, c.vy_mps);
    EXPECT_EQ(k.yaw_rate_radps, c.yaw_rate_radps);
    EXPECT_EQ(k.body_height_m, c.body_height_m);
    EXPECT_EQ(k.gait, c.gait);
  }
}

TEST(Envelope, CommandsOutsideAreScaledOntoTheEllipsoidAlongTheirDirection) {
  const GaitEnvelope e = trot_envelope();
  for (double s : {1.0, 0.6}) {
    for (const OperatorCommand& c : {command(GaitId::kTrot, 4.0, 0, 0), command(GaitId::kTrot, -3.0, 0.2, 0),
                                     command(GaitId::kTrot, 2.5, 1.0, 240), command(GaitId::kTrot, 0.3, -2.0, -30)}) {
      const OperatorCommand k = clamp_to_envelope(e, s, c);
      EXPECT_NEAR(ellipsoid_norm(e, s, k), 1.0, 1e-12);
      const double ratio = k.vx_mps / c.vx_mps;  // every component shrinks by the same factor
      EXPECT_GT(ratio, 0.0);
      EXPECT_LT(ratio, 1.0);
      EXPECT_NEAR(k.vy_mps, ratio * c.vy_mps, 1e-12);
      EXPECT_NEAR(k.yaw_rate_radps, ratio * c.yaw_rate_radps, 1e-12);
    }
  }
  // the friction scale shrinks the limits: 2.5 m/s at s = 0.5 is 1.25
  EXPECT_NEAR(clamp_to_envelope(e, 0.5, command(GaitId::kTrot, 2.5, 0, 0)).vx_mps, 1.25, 1e-12);
  // scales above 1 do not widen it
  EXPECT_NEAR(clamp_to_envelope(e, 2.0, command(GaitId::kTrot, 4.0, 0, 0)).vx_mps, 2.5, 1e-12);
}

TEST(Envelope, ZeroLimitsForceZeroAndHeightsAreClamped) {
  GaitEnvelope e = trot_envelope();
  e.vx_min_mps = 0.0;  // no backward
  e.vy_max_mps = 0.0;
  const OperatorCommand k = clamp_to_envelope(e, 1.0, command(GaitId::kTrot, -0.5, 0.3, 30, 0.3));
  EXPECT_EQ(k.vx_mps, 0.0);
  EXPECT_EQ(k.vy_mps, 0.0);
  EXPECT_NEAR(k.yaw_rate_radps, 30 * kDegToRad, 1e-15);
  EXPECT_EQ(k.body_height_m, 0.40);
  EXPECT_EQ(clamp_to_envelope(e, 1.0, command(GaitId::kTrot, 0, 0, 0, 0.7)).body_height_m, 0.50);
  EXPECT_EQ(clamp_to_envelope(e, 0.0, command(GaitId::kTrot, 1, 0, 0)).vx_mps, 0.0);  // s = 0: stop
}

Envelope envelope() {
  Envelope env;
  env.file = "test";
  env.gaits[static_cast<int>(GaitId::kTrot)] = trot_envelope();
  GaitEnvelope& stand = env.gaits[static_cast<int>(GaitId::kStand)];
  stand.listed = true;
  stand.body_height_min_m = 0.35;
  stand.body_height_max_m = 0.50;
  return env;  // gallop and the others are not listed
}

TEST(Envelope, RuleZeroRefusesUnlistedGaitsAndBoundsStandByTheSteppingGait) {
  const TransitionParams params;  // stepping gait: trot
  const Envelope env = envelope();
  std::uint32_t flags = 0;
  OperatorCommand k = envelope_command(params, kGaits, env, GaitId::kTrot, 1.0, 0.0, command(GaitId::kGallop, 4.0, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kTrot);
  EXPECT_NEAR(k.vx_mps, 2.5, 1e-12);
  EXPECT_TRUE(flags & kGuardRefused);
  EXPECT_TRUE(flags & kGuardEnvelope);

  flags = 0;  // stand with a velocity: trot's limits (it steps), stand's heights
  k = envelope_command(params, kGaits, env, GaitId::kStand, 1.0, 0.0, command(GaitId::kStand, 3.0, 0, 0, 0.36), flags);
  EXPECT_EQ(k.gait, GaitId::kStand);
  EXPECT_NEAR(k.vx_mps, 2.5, 1e-12);
  EXPECT_EQ(k.body_height_m, 0.36);
  EXPECT_EQ(flags, static_cast<std::uint32_t>(kGuardEnvelope));

  flags = 0;  // inside: untouched, no flag
  k = envelope_command(params, kGaits, env, GaitId::kTrot, 1.0, 0.0, command(GaitId::kTrot, 1.0, 0, 0), flags);
  EXPECT_EQ(flags, 0u);
  EXPECT_EQ(k.vx_mps, 1.0);

  TransitionParams off = params;  // the clamp off, or no envelope: the command as given
  off.envelope_clamp = false;
  flags = 0;
  k = envelope_command(off, kGaits, env, GaitId::kTrot, 1.0, 0.0, command(GaitId::kGallop, 4.0, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kGallop);
  EXPECT_EQ(k.vx_mps, 4.0);
  k = envelope_command(params, kGaits, Envelope{}, GaitId::kTrot, 1.0, 0.0, command(GaitId::kGallop, 4.0, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kGallop);
  EXPECT_EQ(flags, 0u);
}

TEST(Envelope, RuleZeroRunsAnotherGaitOnGroundTooSteepForTheCommandedOne) {
  const TransitionParams params;  // stepping gait: trot
  GaitTable gaits{};
  gaits[static_cast<int>(GaitId::kPronk)].max_tilt_deg = 5.0;
  gaits[static_cast<int>(GaitId::kThreeLeg)].max_tilt_deg = 5.0;
  std::uint32_t flags = 0;
  // on level ground (tilt 0) and at the limit: as commanded
  OperatorCommand k = envelope_command(params, gaits, Envelope{}, GaitId::kBound, 1.0, 5.0, command(GaitId::kPronk, 1, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kPronk);
  EXPECT_EQ(flags, 0u);
  // steeper: the running bound goes on (it may be used there), velocities kept
  k = envelope_command(params, gaits, Envelope{}, GaitId::kBound, 1.0, 12.0, command(GaitId::kPronk, 1, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kBound);
  EXPECT_EQ(k.vx_mps, 1.0);
  EXPECT_EQ(flags, static_cast<std::uint32_t>(kGuardTilt));
  // running pronk itself when the ramp is felt: the stepping gait
  flags = 0;
  k = envelope_command(params, gaits, Envelope{}, GaitId::kPronk, 1.0, 12.0, command(GaitId::kPronk, 1, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kTrot);
  EXPECT_TRUE(flags & kGuardTilt);
  // with an envelope the stepping gait's limits apply to the command
  flags = 0;
  k = envelope_command(params, gaits, envelope(), GaitId::kThreeLeg, 1.0, 8.0, command(GaitId::kThreeLeg, 4.0, 0, 0), flags);
  EXPECT_EQ(k.gait, GaitId::kTrot);
  EXPECT_NEAR(k.vx_mps, 2.5, 1e-12);
  EXPECT_TRUE(flags & kGuardTilt);
  EXPECT_TRUE(flags & kGuardEnvelope);
}

/// Every gait entered at up to 3 m/s, 1.5 m/s, 240 deg/s; stand at up to 0.15 m/s forward.
GaitTable entry_gaits() {
  GaitTable gaits;
  for (int g = 0; g < kNumGaits; ++g) {
    gaits[g].id = static_cast<GaitId>(g);
    gaits[g].entry_max_vx_mps = 3.0;
    gaits[g].entry_max_vy_mps = 1.5;
    gaits[g].entry_max_yaw_rate_dps = 240;
  }
  gaits[static_cast<int>(GaitId::kStand)].entry_max_vx_mps = 0.15;
  return gaits;
}

TEST(Envelope, TheGuardFollowsTheClampedCommand) {
  const TransitionParams params;
  GaitTable gaits = entry_gaits();
  const Envelope env = envelope();
  GuardState state = settled_guard_state(params);
  GuardInput in;
  in.running = GaitId::kTrot;
  in.speed_scale = 0.5;  // felt friction half the nominal
  GuardOutput out;
  guard_command(params, gaits, env, in, command(GaitId::kGallop, 3.0, 0, 0), 0.001, state, out);
  EXPECT_EQ(out.command.gait, GaitId::kTrot);
  EXPECT_NEAR(out.command.vx_mps, 1.25, 1e-12);
  EXPECT_TRUE(out.flags & kGuardRefused);
  EXPECT_TRUE(out.flags & kGuardEnvelope);
}

TEST(Envelope, AGaitIsNotEnteredFasterThanItHolds) {
  const TransitionParams params;
  GaitTable gaits = entry_gaits();
  Envelope env = envelope();
  GaitEnvelope bound = trot_envelope();
  bound.vx_max_mps = 2.0;  // bound holds 2 m/s: entered at 2.8 it would not
  bound.vx_min_mps = -0.05;  // backward: capped no lower than stand's 0.15
  env.gaits[static_cast<int>(GaitId::kBound)] = bound;
  auto step = [&](const Envelope& e, double vx, double command_vx) {
    GuardState state = settled_guard_state(params);
    state.vx_f_mps = vx;
    GuardInput in;
    in.running = GaitId::kTrot;
    in.vx_mps = in.followed_vx_mps = vx;
    GuardOutput out;
    guard_command(params, gaits, e, in, command(GaitId::kBound, command_vx, 0, 0), 0.001, state, out);
    return out;
  };
  GuardOutput out = step(env, 2.4, 2.0);
  EXPECT_TRUE(out.flags & kGuardDeferred);  // 2.4 > min(3.0, 2.0)
  EXPECT_EQ(out.command.gait, GaitId::kTrot);
  EXPECT_LT(out.command.vx_mps, 2.4);       // braking towards 0.8 x 2.0
  out = step(env, 1.9, 2.0);
  EXPECT_TRUE(out.flags & kGuardSwitchPending);
  EXPECT_EQ(out.command.gait, GaitId::kBound);
  out = step(Envelope{}, 2.4, 2.0);          // no envelope: the entry speed 3.0 alone
  EXPECT_TRUE(out.flags & kGuardSwitchPending);
  out = step(env, -0.12, -0.05);             // backward: at least stand's entry speed
  EXPECT_TRUE(out.flags & kGuardSwitchPending);
  out = step(env, -0.3, -0.05);
  EXPECT_TRUE(out.flags & kGuardDeferred);
}

}  // namespace
}  // namespace cmpc
