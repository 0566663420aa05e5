#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/gait/gait_schedule.hpp"

namespace cmpc {
namespace {

GaitTable load_gaits() { return load_gait_table(std::string(CMPC_SOURCE_DIR) + "/config/gaits.yaml"); }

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

// The expected table straight from config/gaits.yaml (not through GaitParams): step n's contact
// is the leg's state at the step's middle, phase0 + (n + 1/2) dt / period; a leg is in stance for
// the first stance_fraction of its own cycle, which starts at its offset.
ContactTable expected_table(const std::string& gait_name, double phase0) {
  const YAML::Node g = YAML::LoadFile(std::string(CMPC_SOURCE_DIR) + "/config/gaits.yaml")["gaits"][gait_name];
  const double period = g["period_s"].as<double>();
  const int steps = g["horizon_steps"].as<int>();
  const double dt = period / steps;
  ContactTable t{};
  for (int n = 0; n < steps; ++n) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double local = std::fmod(phase0 + (n + 0.5) * dt / period - g["offsets"][leg].as<double>() + 2.0, 1.0);
      t[n][leg] = local < g["stance_fractions"][leg].as<double>();
    }
  }
  return t;
}

std::string row(const ContactTable& t, int leg, int steps) {
  std::string r;
  for (int n = 0; n < steps; ++n) r += t[n][leg] ? '1' : '0';
  return r;
}

TEST(GaitSchedule, ContactTablesOfTheFlyingTrotAndTheGallop) {
  const GaitTable g = load_gaits();
  ContactTable t{};
  // flying trot (0.3 s, 10 steps of 30 ms, offsets 0/0.5/0.5/0, stance 0.4): diagonal pairs,
  // each in stance for 4 of 10 steps, with a flight step after each pair (steps 4 and 9)
  const GaitParams& flying = g[static_cast<int>(GaitId::kFlyingTrot)];
  contact_table(flying, 0.0, flying.horizon_steps, flying.mpc_dt_s(), t);
  EXPECT_EQ(row(t, 0, 10), "1111000000");  // FR
  EXPECT_EQ(row(t, 1, 10), "0000011110");  // FL
  EXPECT_EQ(row(t, 2, 10), "0000011110");  // HR
  EXPECT_EQ(row(t, 3, 10), "1111000000");  // HL
  int flight = 0;
  for (int n = 0; n < 10; ++n) flight += !t[n][0] && !t[n][1] && !t[n][2] && !t[n][3];
  EXPECT_EQ(flight, 2);
  // gallop (0.3 s, 10 steps, offsets 0/0.2/0.9/0.7, stance 0.4): the rotary sequence FR, FL, HL, HR
  const GaitParams& gallop = g[static_cast<int>(GaitId::kGallop)];
  contact_table(gallop, 0.0, gallop.horizon_steps, gallop.mpc_dt_s(), t);
  EXPECT_EQ(row(t, 0, 10), "1111000000");  // FR touches down at phase 0
  EXPECT_EQ(row(t, 1, 10), "0011110000");  // FL at 0.2
  EXPECT_EQ(row(t, 2, 10), "1110000001");  // HR at 0.9 (its stance wraps into the next cycle)
  EXPECT_EQ(row(t, 3, 10), "1000000111");  // HL at 0.7
  for (int n = 0; n < 10; ++n)  // one gathered flight, after FL lifts off and before HL lands
    EXPECT_EQ(t[n][0] + t[n][1] + t[n][2] + t[n][3] == 0, n == 6) << "step " << n;
  // and from every start phase, both agree with the table computed from the YAML
  for (const auto& [name, id] : {std::pair<std::string, GaitId>{"flying_trot", GaitId::kFlyingTrot},
                                 std::pair<std::string, GaitId>{"gallop", GaitId::kGallop}}) {
    const GaitParams& gait = g[static_cast<int>(id)];
    for (int k = 0; k < 40; ++k) {
      const double phase0 = k / 40.0 + 0.001;
      contact_table(gait, phase0, gait.horizon_steps, gait.mpc_dt_s(), t);
      const ContactTable want = expected_table(name, phase0);
      for (int n = 0; n < gait.horizon_steps; ++n)
        for (int leg = 0; leg < kNumLegs; ++leg)
          EXPECT_EQ(t[n][leg], want[n][leg]) << name << " phase " << phase0 << " step " << n << " leg " << leg;
    }
  }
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

TEST(GaitSchedule, BadGaitFileNamesTheFileLineAndField) {
  auto error = [](const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / "cmpc_gaits_test.yaml").string();
    std::ofstream(path) << text;
    try {
      load_gait_table(path);
    } catch (const YamlError& e) {
      return std::string(e.what()).substr(path.size());
    }
    return std::string("no error");
  };
  std::string good = "gaits:\n";
  for (std::string_view name : kGaitNames)
    good += "  " + std::string(name) + ": {period_s: 0.3, horizon_steps: 10, offsets: [0, 0, 0, 0], stance_fractions: [1, 1, 1, 1], "
            "entry_max_vx_mps: 1, entry_max_vy_mps: 1, entry_max_yaw_rate_dps: 90, max_tilt_deg: 90, max_accel_mps2: 3}\n";
  EXPECT_EQ(error(good), "no error");
  std::string bad = good;
  bad.replace(bad.find("period_s: 0.3"), 13, "period_s: -1");
  EXPECT_EQ(error(bad), ":2: field `gaits.stand.period_s`: expected a number > 0 (s), got -1");
  bad = good;
  bad.replace(bad.rfind("[1, 1, 1, 1]"), 12, "[1, 1, 2, 1]");
  EXPECT_EQ(error(bad), ":9: field `gaits.three_leg.stance_fractions[2]`: expected a number in [0, 1], got 2");
  EXPECT_EQ(error(good + "  canter: {}\n").rfind(":10: field `gaits.canter`: unknown key; expected one of: stand, trot", 0), 0u);
  EXPECT_EQ(error("gaits: {trot: {}}\n"), ":1: field `gaits.stand`: missing; expected a mapping");
}

}  // namespace
}  // namespace cmpc
