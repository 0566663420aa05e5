// Envelope files (robots/envelopes/<robot>.yaml, src/cmpc/config/envelope_file.hpp): every robot
// file's envelope loads, agrees with the entry speeds its controller uses, and bad files name the
// field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/envelope_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "support/robot_files.hpp"

namespace cmpc {
namespace {

const std::string kConfigDir = std::string(CMPC_SOURCE_DIR) + "/config";

TEST(EnvelopeFile, EveryRobotsEnvelopeLoadsAndStatesTheEntrySpeedsItsGuardUses) {
  int with_envelope = 0;
  for (const std::string& path : test::robot_files()) {
    const RobotModel robot = load_robot_model(path);
    if (robot.envelope_file.empty()) continue;
    ++with_envelope;
    const ControllerConfig c = load_controller_config(kConfigDir, robot);
    ASSERT_TRUE(c.envelope.present()) << path;
    EXPECT_EQ(c.envelope.robot, robot.name);
    EXPECT_GE(c.envelope.min_held, 1);
    EXPECT_TRUE(c.envelope.of(GaitId::kStand).listed);
    EXPECT_TRUE(c.envelope.of(c.transitions.stepping_gait).listed) << path << ": the stepping gait must be listed";
    for (int g = 0; g < kNumGaits; ++g) {
      const GaitEnvelope& e = c.envelope.gaits[g];
      if (!e.listed) continue;
      const GaitParams& p = c.gaits[g];
      // the file states them rounded (tools/envelope.py writes 3 significant digits)
      EXPECT_NEAR(e.entry_max_vx_mps, p.entry_max_vx_mps, 0.005 * p.entry_max_vx_mps + 1e-9) << path << " " << gait_name(p.id);
      EXPECT_NEAR(e.entry_max_vy_mps, p.entry_max_vy_mps, 0.005 * p.entry_max_vy_mps + 1e-9) << path << " " << gait_name(p.id);
      EXPECT_NEAR(e.entry_max_yaw_rate_dps, p.entry_max_yaw_rate_dps, 0.005 * p.entry_max_yaw_rate_dps + 1e-9)
          << path << " " << gait_name(p.id);
      EXPECT_LE(e.body_height_min_m, e.body_height_max_m);
    }
  }
  EXPECT_GE(with_envelope, 1);
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string message(const std::string& path, const std::string& robot = "") {
  try {
    load_envelope(path, robot);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

const char* kGood =
    "robot: r\nseeds: 20\nmin_held: 19\ngaits:\n"
    "  stand: {body_height_m: [0.3, 0.5], entry: {vx_mps: 0.1, vy_mps: 0.1, yaw_rate_dps: 20}}\n"
    "  trot: {vx_mps: [-1, 2], vy_mps: 1, yaw_rate_dps: 200, body_height_m: [0.4, 0.5], "
    "entry: {vx_mps: 3, vy_mps: 1.5, yaw_rate_dps: 240}}\n";

TEST(EnvelopeFile, ReadsTheForm) {
  const Envelope e = load_envelope(write("cmpc_env_good.yaml", kGood), "r");
  EXPECT_EQ(e.seeds, 20);
  EXPECT_EQ(e.min_held, 19);
  EXPECT_TRUE(e.of(GaitId::kTrot).listed);
  EXPECT_FALSE(e.of(GaitId::kGallop).listed);
  EXPECT_EQ(e.of(GaitId::kTrot).vx_min_mps, -1.0);
  EXPECT_EQ(e.of(GaitId::kTrot).yaw_rate_max_dps, 200.0);
  EXPECT_EQ(e.of(GaitId::kStand).body_height_min_m, 0.3);
}

TEST(EnvelopeFile, BadFilesNameTheField) {
  auto bad = [](const std::string& from, const std::string& to) {
    std::string text = kGood;
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
    return write("cmpc_env_bad.yaml", text);
  };
  EXPECT_NE(message(write("cmpc_env_good2.yaml", kGood), "other").find("field `robot`"), std::string::npos);
  EXPECT_NE(message(bad("vx_mps: [-1, 2]", "vx_mps: [1, 2]")).find("gaits.trot.vx_mps"), std::string::npos);
  EXPECT_NE(message(bad("vy_mps: 1,", "vy_mps: -1,")).find("gaits.trot.vy_mps"), std::string::npos);
  EXPECT_NE(message(bad("min_held: 19", "min_held: 21")).find("min_held"), std::string::npos);
  EXPECT_NE(message(bad("  trot:", "  trott:")).find("trott"), std::string::npos);
  EXPECT_NE(message(bad("  stand: {body_height_m: [0.3, 0.5], ", "  stand: {")).find("body_height_m"), std::string::npos);
  EXPECT_NE(message(bad("body_height_m: [0.4, 0.5]", "body_height_m: [0.5, 0.4]")).find("gaits.trot.body_height_m"),
            std::string::npos);
  const std::string no_stand = bad(
      "  stand: {body_height_m: [0.3, 0.5], entry: {vx_mps: 0.1, vy_mps: 0.1, yaw_rate_dps: 20}}\n", "");
  EXPECT_NE(message(no_stand).find("stand"), std::string::npos);
  EXPECT_NE(message("/nonexistent/envelope.yaml").find("/nonexistent/envelope.yaml"), std::string::npos);
}

}  // namespace
}  // namespace cmpc
