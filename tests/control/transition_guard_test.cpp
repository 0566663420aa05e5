// The transition guard (src/cmpc/control/transition_guard.hpp): velocity in stand steps, a switch
// into a gait waits for its entry speeds while the command is ramped down, a push steps; and the
// capture-point margin against a brute-force distance to the support polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cmpc/control/transition_guard.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc {
namespace {

constexpr double kDt = 0.001;

GaitTable gaits() {
  GaitTable t;
  for (int g = 0; g < kNumGaits; ++g) {
    t[g].id = static_cast<GaitId>(g);
    t[g].entry_max_vx_mps = 3.0;
    t[g].entry_max_vy_mps = 1.5;
    t[g].entry_max_yaw_rate_dps = 240.0;
  }
  GaitParams& stand = t[static_cast<int>(GaitId::kStand)];
  stand.entry_max_vx_mps = 0.15;
  stand.entry_max_vy_mps = 0.15;
  stand.entry_max_yaw_rate_dps = 20.0;
  GaitParams& three = t[static_cast<int>(GaitId::kThreeLeg)];
  three.entry_max_vx_mps = 0.5;
  three.entry_max_vy_mps = 0.3;
  three.entry_max_yaw_rate_dps = 45.0;
  return t;
}

OperatorCommand command(GaitId gait, double vx = 0.0, double vy = 0.0, double yaw_rate_radps = 0.0) {
  OperatorCommand c;
  c.gait = gait;
  c.vx_mps = vx;
  c.vy_mps = vy;
  c.yaw_rate_radps = yaw_rate_radps;
  return c;
}

/// A closed loop in which the body follows the shaped command exactly and the scheduler switches
/// a requested gait after `switch_delay_s` (a cycle boundary), stand to another gait at once.
struct Loop {
  TransitionParams params;
  GaitTable table = gaits();
  Envelope envelope;  // none: nothing clamped
  GuardState state = settled_guard_state(params);
  GuardInput in;
  GuardOutput out;
  double switch_delay_s = 0.1;
  double pending_s = 0.0;
  bool body_follows = true;

  void tick(const OperatorCommand& raw) {
    guard_command(params, table, envelope, in, raw, kDt, state, out);
    in.followed_vx_mps = out.command.vx_mps;
    in.followed_vy_mps = out.command.vy_mps;
    in.followed_yaw_rate_radps = out.command.yaw_rate_radps;
    if (body_follows) {
      in.vx_mps = out.command.vx_mps;
      in.vy_mps = out.command.vy_mps;
      in.yaw_rate_radps = out.command.yaw_rate_radps;
    }
    if (out.command.gait == in.running) {
      pending_s = 0.0;
    } else if (in.running == GaitId::kStand || (pending_s += kDt) >= switch_delay_s - 1e-9) {
      in.running = out.command.gait;
      pending_s = 0.0;
    }
  }
  /// A body moving at (vx, vy, yaw rate), the guard's filter settled on it.
  void moving(GaitId running, double vx, double vy = 0.0, double w = 0.0) {
    in.running = running;
    in.vx_mps = in.followed_vx_mps = state.vx_f_mps = vx;
    in.vy_mps = in.followed_vy_mps = state.vy_f_mps = vy;
    in.yaw_rate_radps = in.followed_yaw_rate_radps = state.yaw_rate_f_radps = w;
    state.still_s = 0.0;
    state.requested = running;
  }
};

TEST(TransitionGuard, VelocityInStandStepsInTheSteppingGaitAndStandReturnsWhenStill) {
  Loop loop;
  loop.tick(command(GaitId::kStand, 0.3, -0.2, 0.5));
  EXPECT_EQ(loop.out.command.gait, GaitId::kTrot);  // trot entered at rest: requested at once
  EXPECT_TRUE(loop.out.flags & kGuardStepping);
  EXPECT_TRUE(loop.out.flags & kGuardSwitchPending);
  EXPECT_EQ(loop.in.running, GaitId::kTrot);  // the scheduler leaves stand at once
  loop.tick(command(GaitId::kStand, 0.3, -0.2, 0.5));
  EXPECT_EQ(loop.out.command.vx_mps, 0.3);  // trot runs: the command passes
  EXPECT_EQ(loop.out.command.vy_mps, -0.2);
  EXPECT_EQ(loop.out.command.yaw_rate_radps, 0.5);
  EXPECT_EQ(loop.out.flags, kGuardStepping);
  for (int i = 0; i < 2000; ++i) loop.tick(command(GaitId::kStand, 0.3, -0.2, 0.5));
  EXPECT_EQ(loop.out.command.gait, GaitId::kTrot);
  EXPECT_EQ(loop.out.flags, kGuardStepping);
  // the command drops to zero: the body stops (here at once, the filter still sees it moving for a
  // while), stand is requested settle_time_s after the filtered speeds are within stand's
  int ticks_to_stand_request = -1;
  for (int i = 0; i < 3000 && ticks_to_stand_request < 0; ++i) {
    loop.tick(command(GaitId::kStand));
    if (loop.out.command.gait == GaitId::kStand) ticks_to_stand_request = i;
  }
  ASSERT_GT(ticks_to_stand_request, 0);
  EXPECT_GE(ticks_to_stand_request * kDt, loop.params.settle_time_s);
  EXPECT_LT(ticks_to_stand_request * kDt, loop.params.settle_time_s + 0.5);
  for (int i = 0; i < 200; ++i) loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.in.running, GaitId::kStand);
  EXPECT_EQ(loop.out.flags, 0u);
}

TEST(TransitionGuard, CommandsWithinTheDeadBandKeepTheStand) {
  Loop loop;
  const double db = loop.params.command_deadband_mps, dw = loop.params.command_deadband_dps * kDegToRad;
  for (int i = 0; i < 100; ++i) loop.tick(command(GaitId::kStand, db, -db, dw));
  EXPECT_EQ(loop.out.command.gait, GaitId::kStand);
  EXPECT_EQ(loop.out.flags, kGuardClamped);  // ... and zeroed: a stand follows no velocity
  EXPECT_EQ(loop.out.command.vx_mps, 0.0);
  EXPECT_EQ(loop.out.command.vy_mps, 0.0);
  EXPECT_EQ(loop.out.command.yaw_rate_radps, 0.0);
  loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.out.flags, 0u);
  loop.tick(command(GaitId::kStand, 0.0, 1.01 * db));
  EXPECT_EQ(loop.out.command.gait, GaitId::kTrot);
}

TEST(TransitionGuard, StandAtSpeedDeceleratesInTheRunningGaitFirst) {
  Loop loop;
  loop.moving(GaitId::kFlyingTrot, 2.0, 0.0, 1.0);
  const GaitParams& stand = loop.table[static_cast<int>(GaitId::kStand)];
  loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.out.command.gait, GaitId::kFlyingTrot);
  EXPECT_EQ(loop.out.flags, kGuardDeferred | kGuardClamped);
  EXPECT_NEAR(loop.out.command.vx_mps, 2.0 - loop.params.decel_mps2 * kDt, 1e-12);  // the documented ramp
  EXPECT_NEAR(loop.out.command.yaw_rate_radps, 1.0 - loop.params.yaw_decel_dps2 * kDegToRad * kDt, 1e-12);
  double t_request = -1.0;
  for (int i = 1; i < 5000; ++i) {
    const double vx_before = loop.in.vx_mps;
    loop.tick(command(GaitId::kStand));
    if (loop.in.running != GaitId::kStand) {
      EXPECT_LE(vx_before - loop.out.command.vx_mps, loop.params.decel_mps2 * kDt + 1e-12);
    }
    if (t_request < 0.0 && loop.out.command.gait == GaitId::kStand) {
      t_request = i * kDt;
      EXPECT_LE(std::abs(loop.state.vx_f_mps), stand.entry_max_vx_mps);  // entered only when slow ...
      EXPECT_LE(std::abs(loop.state.yaw_rate_f_radps), stand.entry_max_yaw_rate_dps * kDegToRad);
      EXPECT_GE(loop.state.still_s, loop.params.settle_time_s - 1e-9);   // ... and still long enough
    }
  }
  // 2 m/s at 1.5 m/s^2: 1.33 s to zero; then the filter's lag and the settling time
  EXPECT_GT(t_request, 2.0 / loop.params.decel_mps2 - 0.2);
  EXPECT_LT(t_request, 2.0 / loop.params.decel_mps2 + loop.params.settle_time_s + 0.5);
  EXPECT_EQ(loop.in.running, GaitId::kStand);
}

TEST(TransitionGuard, AGaitIsEnteredWithinItsEntrySpeedsAndTheCommandHeldUntilItRuns) {
  Loop loop;
  loop.switch_delay_s = 0.3;
  loop.moving(GaitId::kFlyingTrot, 1.5);
  const GaitParams& three = loop.table[static_cast<int>(GaitId::kThreeLeg)];
  const double held = loop.params.entry_margin * three.entry_max_vx_mps;
  bool requested = false, switched = false;
  for (int i = 0; i < 4000; ++i) {
    const GaitId running_before = loop.in.running;
    loop.tick(command(GaitId::kThreeLeg, 1.5));
    if (running_before == GaitId::kThreeLeg) {  // running: the operator's command, unshaped
      EXPECT_EQ(loop.out.command.vx_mps, 1.5);
      EXPECT_EQ(loop.out.flags, 0u);
      switched = true;
      continue;
    }
    if (loop.out.command.gait == GaitId::kThreeLeg) {
      if (!requested) {
        EXPECT_LE(std::abs(loop.state.vx_f_mps), three.entry_max_vx_mps);
      }
      requested = true;
      EXPECT_TRUE(loop.out.flags & kGuardSwitchPending);
      EXPECT_LE(loop.out.command.vx_mps, held + 1e-12);  // held within the entry speeds until it runs
    } else {
      EXPECT_FALSE(requested);  // once requested, never withdrawn
      EXPECT_TRUE(loop.out.flags & kGuardDeferred);
      EXPECT_EQ(loop.out.command.gait, GaitId::kFlyingTrot);
      EXPECT_GE(loop.out.command.vx_mps, held - 1e-12);
    }
  }
  EXPECT_TRUE(requested);
  EXPECT_TRUE(switched);
  EXPECT_EQ(loop.in.running, GaitId::kThreeLeg);
}

TEST(TransitionGuard, ACancelledSwitchGivesTheCommandBack) {
  Loop loop;
  loop.moving(GaitId::kTrot, 2.0);
  for (int i = 0; i < 200; ++i) loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.out.command.gait, GaitId::kTrot);
  EXPECT_LT(loop.out.command.vx_mps, 2.0 - 0.2);
  loop.tick(command(GaitId::kTrot, 2.0));
  EXPECT_EQ(loop.out.command.vx_mps, 2.0);
  EXPECT_EQ(loop.out.flags, 0u);
}

TEST(TransitionGuard, APushOnAStandingRobotStepsAtOnceAndStandReturnsWhenSettled) {
  Loop loop;
  loop.body_follows = false;
  loop.in.capture_margin_m = 0.1;
  for (int i = 0; i < 100; ++i) loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.out.command.gait, GaitId::kStand);
  // pushed: 2 m/s sideways (above trot's entry speed), the capture point outside
  loop.in.vy_mps = 2.0;
  loop.in.capture_margin_m = -0.01;
  loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.out.command.gait, GaitId::kTrot);  // at once: no entry rule
  EXPECT_EQ(loop.out.flags, kGuardPushRecovery);
  EXPECT_EQ(loop.out.command.vy_mps, 0.0);
  EXPECT_EQ(loop.in.running, GaitId::kTrot);
  loop.in.capture_margin_m = 0.0;  // not looked at while trotting
  for (int i = 0; i < 1000; ++i) {  // caught: slowing down
    loop.in.vy_mps = 2.0 * (1.0 - i / 999.0);
    loop.tick(command(GaitId::kStand));
    ASSERT_EQ(loop.out.command.gait, GaitId::kTrot) << i;
    EXPECT_EQ(loop.out.flags, kGuardPushRecovery);
  }
  int ticks = 0;
  while (loop.out.command.gait != GaitId::kStand && ticks < 5000) {
    loop.tick(command(GaitId::kStand));
    ++ticks;
  }
  EXPECT_GE(ticks * kDt, loop.params.settle_time_s);
  EXPECT_LT(ticks * kDt, loop.params.settle_time_s + 0.5);
}

TEST(TransitionGuard, NoPushRecoveryWhenItIsOff) {
  Loop loop;
  loop.params.push_recovery = false;
  loop.body_follows = false;
  loop.in.capture_margin_m = -0.2;
  loop.in.vy_mps = 1.3;
  loop.tick(command(GaitId::kStand));
  EXPECT_EQ(loop.out.command.gait, GaitId::kStand);
  EXPECT_EQ(loop.out.flags, 0u);
}

// Inside a convex polygon the smallest distance to the lines of its edges is the distance to its
// boundary: compared with the nearest of many points along the boundary.
TEST(CapturePoint, MarginIsTheDistanceToTheSupportPolygonLessTheMargin) {
  std::array<Vec3, kNumLegs> feet;
  feet[kFrontRight] = Vec3(0.32, -0.18, 0.0);
  feet[kFrontLeft] = Vec3(0.30, 0.21, 0.0);
  feet[kHindRight] = Vec3(-0.29, -0.20, 0.0);
  feet[kHindLeft] = Vec3(-0.31, 0.19, 0.01);
  const double g = 9.8, h = 0.45, w0 = std::sqrt(g / h), margin = 0.05;
  const std::array<int, 4> ring = {kFrontRight, kFrontLeft, kHindLeft, kHindRight};
  auto boundary_distance = [&](const Eigen::Vector2d& q) {
    double d = 1e9;
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector2d a = feet[ring[e]].head<2>(), b = feet[ring[(e + 1) % 4]].head<2>();
      for (int k = 0; k <= 20000; ++k) d = std::min(d, (a + (b - a) * (k / 20000.0) - q).norm());
    }
    return d;
  };
  const Vec3 p(0.01, -0.02, 0.45);
  for (const Vec3& v : {Vec3(0, 0, 0), Vec3(0.3, 0.1, 0), Vec3(-0.2, 0.4, 0), Vec3(0.5, -0.3, 0.2)}) {
    const Eigen::Vector2d cp = p.head<2>() + v.head<2>() / w0;
    EXPECT_NEAR(capture_point_margin_m(feet, p, v, h, g, margin), boundary_distance(cp) - margin, 1e-4) << v.transpose();
  }
  // outside: negative, and more so further out
  const double m1 = capture_point_margin_m(feet, p, Vec3(0.0, 1.3, 0.0), h, g, margin);
  const double m2 = capture_point_margin_m(feet, p, Vec3(0.0, 1.6, 0.0), h, g, margin);
  EXPECT_LT(m1, 0.0);
  EXPECT_LT(m2, m1);
  EXPECT_LT(capture_point_margin_m(feet, p, Vec3(-2.0, 0.0, 0.0), h, g, 0.0), 0.0);
  // the shrunk polygon: a capture point 3 cm inside an edge is outside with a 5 cm margin
  const double vy_3cm_in = (0.18 - 0.03) * w0;  // near the right edge (y ~ -0.19)
  EXPECT_LT(capture_point_margin_m(feet, Vec3(0, 0, 0.45), Vec3(0, -vy_3cm_in, 0), h, g, margin), 0.0);
  EXPECT_GT(capture_point_margin_m(feet, Vec3(0, 0, 0.45), Vec3(0, -vy_3cm_in, 0), h, g, 0.0), 0.0);
}

}  // namespace
}  // namespace cmpc
