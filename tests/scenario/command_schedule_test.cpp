// Commands hold until the next entry, unspecified fields persist, ramp_s ramps linearly.
#include "cmpc/scenario/command_schedule.hpp"

#include <gtest/gtest.h>

namespace cmpc::scenario {
namespace {

TEST(CommandSchedule, HoldsPersistsAndRamps) {
  std::vector<CommandEntry> e(4);
  e[0].t_s = 0.0;
  e[0].gait = GaitId::kStand;
  e[1].t_s = 2.0;
  e[1].gait = GaitId::kTrot;
  e[2].t_s = 3.0;
  e[2].vx_mps = 1.0;
  e[2].ramp_s = 1.0;
  e[3].t_s = 3.5;
  e[3].yaw_rate_dps = 90.0;
  OperatorCommand initial;
  initial.body_height_m = 0.45;
  const CommandSchedule s(e, initial);
  EXPECT_EQ(s.at(1.0).gait, GaitId::kStand);
  EXPECT_EQ(s.at(2.0).gait, GaitId::kTrot);
  EXPECT_DOUBLE_EQ(s.at(2.9).vx_mps, 0.0);
  EXPECT_NEAR(s.at(3.25).vx_mps, 0.25, 1e-12);
  EXPECT_NEAR(s.at(3.75).vx_mps, 0.75, 1e-12);  // the ramp carries on through entry 3
  EXPECT_NEAR(s.at(3.75).yaw_rate_radps, M_PI / 2, 1e-12);  // dps -> rad/s, no ramp
  EXPECT_DOUBLE_EQ(s.at(5.0).vx_mps, 1.0);
  EXPECT_EQ(s.at(5.0).gait, GaitId::kTrot);  // persists
  EXPECT_DOUBLE_EQ(s.at(5.0).body_height_m, 0.45);
}

TEST(CommandSchedule, RampStartsFromTheValueInProgress) {
  std::vector<CommandEntry> e(2);
  e[0].t_s = 0.0;
  e[0].vx_mps = 1.0;
  e[0].ramp_s = 2.0;
  e[1].t_s = 1.0;
  e[1].vx_mps = 0.0;
  e[1].ramp_s = 1.0;
  const CommandSchedule s(e, OperatorCommand{});
  EXPECT_NEAR(s.at(1.0).vx_mps, 0.5, 1e-12);
  EXPECT_NEAR(s.at(1.5).vx_mps, 0.25, 1e-12);
  EXPECT_NEAR(s.at(2.5).vx_mps, 0.0, 1e-12);
}

}  // namespace
}  // namespace cmpc::scenario
