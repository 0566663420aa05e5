// config/controller.yaml through the field tables: the C++ defaults equal the file (one source of
// defaults), every key is documented, and bad files and overrides are reported with the file, the
// line, the dotted field and the expected form.
#include "cmpc/config/controller_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cmpc/config/yaml_error.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/config/robot_file.hpp"

namespace cmpc {
namespace {

const std::string kConfigDir = std::string(CMPC_SOURCE_DIR) + "/config";

// Every C++ default that remains equals config/controller.yaml, struct by struct, field by field.
TEST(ControllerFile, CppDefaultsEqualTheYaml) {
  const ControllerConfig loaded = load_controller_config(kConfigDir);
  std::string differing;
  for (const std::string& key : config::differing_fields(ControllerConfig{}, loaded)) differing += key + " ";
  EXPECT_EQ(differing, "");
  // the comparison can fail: a changed value is found under its dotted key
  ControllerConfig changed = loaded;
  changed.leg.swing_natural_frequency_hz = 8.0;
  changed.safety.guard.damping_Nms_per_rad += 1.0;
  changed.mpc.body.inertia_body_kgm2(0, 0) += 0.1;
  const std::vector<std::string> keys = config::differing_fields(changed, loaded);
  EXPECT_EQ(keys, (std::vector<std::string>{"mpc.inertia_body_kgm2", "leg_control.swing_natural_frequency_hz",
                                            "safety.damping_Nms_per_rad"}));
  // the weights have no C++ default: the file's are the production ones
  EXPECT_EQ(ControllerConfig{}.mpc.weights, StateVec::Zero());
  EXPECT_DOUBLE_EQ(loaded.mpc.weights[kPos], 2.0);
  EXPECT_DOUBLE_EQ(loaded.mpc.weights[kPos + 2], 50.0);
}

// GaitParams{} is the stand gait of config/gaits.yaml.
TEST(ControllerFile, GaitDefaultsAreTheStandGait) {
  const ControllerConfig loaded = load_controller_config(kConfigDir);
  EXPECT_TRUE(config::differing_fields(GaitParams{}, loaded.gaits[static_cast<int>(GaitId::kStand)]).empty());
  EXPECT_EQ(config::differing_fields(GaitParams{}, loaded.gaits[static_cast<int>(GaitId::kTrot)]),
            (std::vector<std::string>{"offsets", "stance_fractions"}));
}

// The tables document every key the file has, and every documented key is in the file.
TEST(ControllerFile, TablesDocumentEveryKeyOfTheFile) {
  const std::vector<config::FieldDoc> docs = config::controller_field_docs();
  std::set<std::string> documented;
  for (const config::FieldDoc& d : docs) {
    EXPECT_FALSE(d.doc.empty()) << d.key;
    EXPECT_FALSE(d.form.empty()) << d.key;
    EXPECT_TRUE(documented.insert(d.key).second) << d.key << " documented twice";
  }
  EXPECT_TRUE(documented.count("leg_control.swing_natural_frequency_hz"));
  EXPECT_TRUE(documented.count("standup.kp_Nm_per_rad"));
  EXPECT_TRUE(documented.count("safety.enabled"));
  EXPECT_TRUE(documented.count("faults.infeasible_qp_updates"));
  // a key removed from the file is missing: every documented key is required
  for (const std::string& key : {std::string("standup.duration_s"), std::string("estimator.kalman.slip_velocity_mps")}) {
    try {
      load_controller_config(kConfigDir, {{key.substr(0, key.rfind('.')), "{}"}});
      ADD_FAILURE() << key << " is not required";
    } catch (const YamlError& e) {
      EXPECT_NE(e.problem().find("missing; expected"), std::string::npos) << e.what();
    }
  }
  const std::vector<config::FieldDoc> gait = config::gait_field_docs();
  ASSERT_EQ(gait.size(), 4u);
  EXPECT_EQ(gait[0].key, "gaits.<name>.period_s");
  EXPECT_EQ(gait[0].unit, "s");
}

std::string error_of(const std::map<std::string, std::string>& overrides) {
  try {
    load_controller_config(kConfigDir, overrides);
  } catch (const YamlError& e) {
    return e.field() + ": " + e.problem();
  }
  return "no error";
}

TEST(ControllerFile, OverridesAreReadByTheTables) {
  const ControllerConfig c = load_controller_config(
      kConfigDir, {{"mpc.alpha", "2e-6"}, {"standup.kp_Nm_per_rad", "500"}, {"safety.enabled", "false"},
                   {"faults.infeasible_qp_updates", "3"}, {"mpc.weights.p", "[1, 1, 40]"}});
  EXPECT_DOUBLE_EQ(c.mpc.alpha, 2e-6);
  EXPECT_DOUBLE_EQ(c.standup.kp_Nm_per_rad, 500.0);
  EXPECT_FALSE(c.safety.enabled);
  EXPECT_EQ(c.faults.infeasible_qp_updates, 3);
  EXPECT_DOUBLE_EQ(c.mpc.weights[kPos + 2], 40.0);
  EXPECT_EQ(error_of({{"standup.kp", "300"}}),
            "standup.kp: unknown key; expected one of: duration_s, kp_Nm_per_rad, kd_Nms_per_rad, weight_feedforward");
  EXPECT_EQ(error_of({{"safety.fault_persist_ticks", "2.5"}}),
            "safety.fault_persist_ticks: expected an integer in [1, 1000000000], got 2.5");
  EXPECT_EQ(error_of({{"safety.enabled", "maybe"}}), "safety.enabled: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of({{"faults.infeasible_qp_updates", "-1"}}),
            "faults.infeasible_qp_updates: expected an integer >= 0, got -1");
  EXPECT_EQ(error_of({{"leg_control.swing_damping_ratio", "7"}}),
            "leg_control.swing_damping_ratio: expected a number in [0, 5], got 7");
  EXPECT_EQ(error_of({{"mpc.solver", "simplex"}}), "mpc.solver: expected least_distance, active_set or ipm, got 'simplex'");
  EXPECT_EQ(error_of({{"mpc.alpha.x", "1"}}).rfind("mpc.alpha: expected a section above `x`", 0), 0u);
  EXPECT_EQ(error_of({{"bogus.x", "1"}}).rfind("bogus: unknown key; expected one of: mpc, ", 0), 0u);
}

TEST(ControllerFile, OverrideForFieldFollowsTheDottedPath) {
  const std::map<std::string, std::string> o = {{"footholds.centripetal_gain", "1"}, {"mpc.weights", "{}"}, {"bogus.x", "1"}};
  EXPECT_EQ(config::override_for_field("mpc.weights.[1]", o), "mpc.weights");
  EXPECT_EQ(config::override_for_field("mpc.weights", o), "mpc.weights");
  EXPECT_EQ(config::override_for_field("bogus", o), "bogus.x");
  EXPECT_EQ(config::override_for_field("footholds.max_step_from_hip_m", o), std::nullopt);
  EXPECT_EQ(config::override_for_field("mpc.weightsx", o), std::nullopt);
}

// A bad override is the override's error (ControllerConfigError with its key); a bad file is the
// file's, with its line.
TEST(ControllerFile, FactoryNamesTheOverrideOrTheFileLine) {
  const RobotModel robot = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  ControllerSetup setup;
  setup.robot = &robot;
  setup.config_dir = kConfigDir;
  setup.overrides = {{"footholds.centripetal_gain", "1.0"}, {"safety.max_gyro_radps", "-3"}};
  try {
    make_controller(setup);
    FAIL() << "no error";
  } catch (const ControllerConfigError& e) {
    EXPECT_EQ(e.key(), "safety.max_gyro_radps");
    EXPECT_STREQ(e.what(), "expected a number > 0 (rad/s), got -3");
  }
  const std::string dir = (std::filesystem::temp_directory_path() / "cmpc_bad_config").string();
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kConfigDir + "/gaits.yaml", dir + "/gaits.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kConfigDir + "/controller.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("swing_damping_ratio: 0.8"), 24, "swing_damping_ratio: [1]");
  std::ofstream(dir + "/controller.yaml") << yaml;
  setup.config_dir = dir;
  setup.overrides = {{"footholds.centripetal_gain", "1.0"}};
  try {
    make_controller(setup);
    FAIL() << "no error";
  } catch (const YamlError& e) {
    EXPECT_EQ(e.file(), dir + "/controller.yaml");
    EXPECT_GT(e.line(), 1);
    EXPECT_EQ(e.field(), "leg_control.swing_damping_ratio");
    EXPECT_EQ(std::string(e.what()), dir + "/controller.yaml:" + std::to_string(e.line()) +
                                         ": field `leg_control.swing_damping_ratio`: expected a number, got a list");
  }
}

}  // namespace
}  // namespace cmpc
