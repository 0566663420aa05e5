#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cmpc/gait/gait_schedule.hpp"

namespace cmpc {
namespace {

GaitTable load_gaits() {
  return gait_table_from_yaml(YAML::LoadFile(std::string(CMPC_SOURCE_DIR) + "/config/gaits.yaml"), "config/gaits.yaml");
}

TEST(GaitSchedule, LoadsEveryGaitWithThePapersTimings) {
  const GaitTable g = load_gaits();
  const GaitParams& bound = g[static_cast<int>(GaitId::kBound)];
  EXPECT_NEAR(bound.stance_duration_s(0), 0.090, 1e-12);  // Sec. V-E: 90 ms stance
  EXPECT_NEAR(bound.swing_duration_s(0), 0.210, 1e-12);   // 210 ms swing
  const GaitParams& pronk = g[static_cast<int>(GaitId::kPronk)];
  EXPECT_NEAR(pronk.stance_duration_s(2), 0.150, 1e-12);  // Sec. V-D: 150 ms on the ground
  EXPECT_NEAR(pronk.swing_duration_s(2), 0.350, 1e-12);   // 350 ms flight
  for (const GaitParams& gait : g) {
    EXPECT_GE(gait.horizon_steps, 10);
    EXPECT_LE(gait.horizon_steps, 16);
    EXPECT_GE(gait.mpc_dt_s(), 0.02);  // MPC at 25-50 Hz
    EXPECT_LE(gait.mpc_dt_s(), 0.04);
  }
}

TEST(GaitSchedule, ContactTablesPerGait) {
  const GaitTable g = load_gaits();
  ContactTable t{};
  const GaitParams& trot = g[static_cast<int>(GaitId::kTrot)];
  contact_table(trot, 0.0, trot.horizon_steps, trot.mpc_dt_s(), t);
  for (int n = 0; n < trot.horizon_steps; ++n) {
    EXPECT_EQ(t[n][0], t[n][3]) << n;  // diagonal pairs move together
    EXPECT_EQ(t[n][1], t[n][2]) << n;
    EXPECT_NE(t[n][0], t[n][1]) << n;  // and alternate
  }
  EXPECT_TRUE(t[0][0]);
  EXPECT_FALSE(t[9][0]);

  const GaitParams& pace = g[static_cast<int>(GaitId::kPace)];
  contact_table(pace, 0.0, pace.horizon_steps, pace.mpc_dt_s(), t);
  for (int n = 0; n < 10; ++n) EXPECT_EQ(t[n][0], t[n][2]);  // right side together

  const GaitParams& bound = g[static_cast<int>(GaitId::kBound)];
  contact_table(bound, 0.0, bound.horizon_steps, bound.mpc_dt_s(), t);
  int stance_steps = 0;
  for (int n = 0; n < 10; ++n) {
    EXPECT_EQ(t[n][0], t[n][1]);  // front pair
    EXPECT_EQ(t[n][2], t[n][3]);  // hind pair
    stance_steps += t[n][0];
  }
  EXPECT_EQ(stance_steps, 3);  // 90 ms of 300 ms

  const GaitParams& pronk = g[static_cast<int>(GaitId::kPronk)];
  contact_table(pronk, 0.0, pronk.horizon_steps, pronk.mpc_dt_s(), t);
  int flight = 0;
  for (int n = 0; n < 16; ++n) flight += !t[n][0] && !t[n][1] && !t[n][2] && !t[n][3];
  EXPECT_GE(flight, 10);

  const GaitParams& three = g[static_cast<int>(GaitId::kThreeLeg)];
  contact_table(three, 0.0, three.horizon_steps, three.mpc_dt_s(), t);
  for (int n = 0; n < three.horizon_steps; ++n) {
    EXPECT_FALSE(t[n][0]);  // held up
    EXPECT_GE(t[n][1] + t[n][2] + t[n][3], 2);
  }
  const GaitParams& stand = g[static_cast<int>(GaitId::kStand)];
  contact_table(stand, 0.37, stand.horizon_steps, stand.mpc_dt_s(), t);
  for (int n = 0; n < 10; ++n) EXPECT_TRUE(t[n][0] && t[n][1] && t[n][2] && t[n][3]);
}

TEST(GaitSchedule, LegPhaseTiming) {
  const GaitTable g = load_gaits();
  const GaitParams& trot = g[static_cast<int>(GaitId::kTrot)];
  LegPhase p = leg_phase(trot, 0, 0.25);
  EXPECT_TRUE(p.stance);
  EXPECT_NEAR(p.phase, 0.5, 1e-12);
  EXPECT_NEAR(p.time_left_s, 0.25 * 0.33, 1e-12);
  p = leg_phase(trot, 1, 0.25);  // leg 1 swings during the first half
  EXPECT_FALSE(p.stance);
  EXPECT_NEAR(p.phase, 0.5, 1e-12);
}

TEST(GaitSchedule, ChangesOnlyAtCycleBoundary) {
  const GaitTable g = load_gaits();
  GaitScheduler s(g, GaitId::kStand);
  s.request(GaitId::kTrot);  // from stand: immediately
  EXPECT_EQ(s.current(), GaitId::kTrot);
  for (int i = 0; i < 100; ++i) s.advance(0.001);
  s.request(GaitId::kFlyingTrot);
  EXPECT_EQ(s.current(), GaitId::kTrot);
  double t = 0.1;
  while (s.current() == GaitId::kTrot) {
    s.advance(0.001);
    t += 0.001;
    ASSERT_LT(t, 0.34);
  }
  EXPECT_NEAR(t, 0.33, 0.0015);  // at the end of the trot cycle
  EXPECT_NEAR(s.phase(), 0.0, 1e-12);
}

TEST(GaitSchedule, BadGaitFileNamesTheField) {
  YAML::Node root = YAML::Load("gaits: {trot: {period_s: -1, horizon_steps: 10, offsets: [0,0,0,0], stance_fractions: [1,1,1,1]}}");
  try {
    gait_table_from_yaml(root, "g.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("g.yaml: gaits.trot.period_s"), std::string::npos) << e.what();
  }
  root = YAML::Load("gaits: {canter: {}}");
  EXPECT_THROW(gait_table_from_yaml(root, "g.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace cmpc
