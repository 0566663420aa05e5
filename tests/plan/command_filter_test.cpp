// The command filter (src/cmpc/plan/command_filter.hpp): rate limits, pass-through fields and the
// integrated x-y target.
#include <gtest/gtest.h>

#include <cmath>

#include "cmpc/plan/command_filter.hpp"

namespace cmpc {
namespace {

constexpr double kDt = 0.001;

TEST(CommandFilter, RateLimitsVelocityYawRateAndHeight) {
  const CommandFilterParams p;
  CommandFilterState s;
  s.command.body_height_m = 0.45;
  OperatorCommand raw;
  raw.vx_mps = 1.0;
  raw.vy_mps = -1.0;
  raw.yaw_rate_radps = 2.0;
  raw.body_height_m = 0.35;
  BodyState body;
  filter_command(p, raw, body, kDt, s);
  EXPECT_NEAR(s.command.vx_mps, p.max_accel_mps2 * kDt, 1e-15);
  EXPECT_NEAR(s.command.vy_mps, -p.max_accel_mps2 * kDt, 1e-15);
  EXPECT_NEAR(s.command.yaw_rate_radps, p.max_yaw_accel_radps2 * kDt, 1e-15);
  EXPECT_NEAR(s.command.body_height_m, 0.45 - p.max_body_height_rate_mps * kDt, 1e-15);
  for (int i = 0; i < 1000; ++i) filter_command(p, raw, body, kDt, s);  // 1 s: every target reached
  EXPECT_DOUBLE_EQ(s.command.vx_mps, 1.0);
  EXPECT_DOUBLE_EQ(s.command.vy_mps, -1.0);
  EXPECT_DOUBLE_EQ(s.command.yaw_rate_radps, 2.0);
  EXPECT_DOUBLE_EQ(s.command.body_height_m, 0.35);
}

TEST(CommandFilter, GaitSwingHeightAndStanceWidthPassThrough) {
  CommandFilterState s;
  // gait, vx, vy, yaw rate, body height, swing height, stance width
  const OperatorCommand raw{GaitId::kBound, 0.0, 0.0, 0.0, 0.45, 0.2, 0.3};
  filter_command(CommandFilterParams{}, raw, BodyState{}, kDt, s);
  EXPECT_EQ(s.command.gait, GaitId::kBound);
  EXPECT_EQ(s.command.swing_height_m, 0.2);
  EXPECT_EQ(s.command.stance_width_m, 0.3);
}

TEST(CommandFilter, TargetIntegratesAlongTheHeadingAndStaysNearTheBody) {
  CommandFilterParams p;
  p.max_accel_mps2 = 1e9;  // no rate limit: the velocity is the command at once
  CommandFilterState s;
  BodyState body;
  body.rpy_rad.z() = M_PI / 2;  // facing +y
  OperatorCommand raw;
  raw.vx_mps = 1.0;
  for (int i = 0; i < 50; ++i) filter_command(p, raw, body, kDt, s);
  EXPECT_NEAR(s.p_target_xy_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.p_target_xy_m.y(), 0.05, 1e-12);
  // the body does not follow: the target stops max_position_error_m ahead of it
  for (int i = 0; i < 500; ++i) filter_command(p, raw, body, kDt, s);
  EXPECT_NEAR(s.p_target_xy_m.norm(), p.max_position_error_m, 1e-12);
  EXPECT_NEAR(s.p_target_xy_m.y(), p.max_position_error_m, 1e-12);
}

}  // namespace
}  // namespace cmpc
