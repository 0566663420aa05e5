// config/controller.yaml through the field tables: the C++ defaults equal the file (one source of
// defaults), every key is documented, and bad files and overrides are reported with the file, the
// line, the dotted field and the expected form.
#include "cmpc/config/controller_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cmpc/config/yaml_error.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/mpc_model.hpp"
#include "cmpc/robot/composite_body.hpp"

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
  changed.mpc_model.inertia_body_kgm2 = Vec3(0.5, 2.0, 2.0);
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
            (std::vector<std::string>{"offsets", "stance_fractions", "entry_max_vx_mps", "entry_max_vy_mps",
                                      "entry_max_yaw_rate_dps"}));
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
  ASSERT_EQ(gait.size(), 9u);
  EXPECT_EQ(gait[0].key, "gaits.<name>.period_s");
  EXPECT_EQ(gait[0].unit, "s");
}

// The MPC's body: config/controller.yaml sets none of it; Cheetah 3's robot file sets Table I's;
// a scenario's override wins over the robot file; a robot file that sets nothing gets its own
// multibody model at the nominal stance.
TEST(ControllerFile, TheMpcBodyComesFromTheRobot) {
  const ControllerConfig shared = load_controller_config(kConfigDir);
  EXPECT_FALSE(shared.mpc_model.mass_kg || shared.mpc_model.inertia_body_kgm2 || shared.mpc_model.com_body_m ||
               shared.mpc_model.f_max_N);
  const RobotModel cheetah3 = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  const ControllerConfig table_i = load_controller_config(kConfigDir, cheetah3);
  EXPECT_DOUBLE_EQ(table_i.mpc.body.mass_kg, 43.0);
  EXPECT_EQ(table_i.mpc.body.inertia_body_kgm2, Mat3(Vec3(0.41, 2.1, 2.1).asDiagonal()));
  EXPECT_EQ(table_i.mpc_com_body_m, Vec3::Zero());
  EXPECT_DOUBLE_EQ(table_i.mpc.f_max_N, 666.0);
  const ControllerConfig heavier = load_controller_config(kConfigDir, cheetah3, {{"mpc.mass_kg", "47"}});
  EXPECT_DOUBLE_EQ(heavier.mpc.body.mass_kg, 47.0);
  EXPECT_DOUBLE_EQ(heavier.mpc.f_max_N, 666.0);

  RobotModel own = cheetah3;
  own.controller_settings.clear();
  const ControllerConfig computed = load_controller_config(kConfigDir, own);
  const Inertial whole = nominal_composite_body(own);
  EXPECT_DOUBLE_EQ(computed.mpc.body.mass_kg, own.total_mass_kg());
  EXPECT_LT((computed.mpc.body.inertia_body_kgm2 - whole.inertia_kgm2).norm(), 1e-12);
  EXPECT_GT(std::abs(computed.mpc.body.inertia_body_kgm2(0, 2)), 0.01);  // products of inertia kept
  EXPECT_EQ(computed.mpc_com_body_m, whole.com_m);
  EXPECT_DOUBLE_EQ(computed.mpc.f_max_N, kMpcForceLimitFraction * nominal_leg_force_limit_N(own));
  EXPECT_NEAR(computed.mpc.f_max_N, 666.0, 15.0);  // Table I's f_max is the same fraction of what the joints hold
  // the other robots set nothing: their own bodies
  for (const char* name : {"mini_cheetah", "go2"}) {
    const RobotModel r = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/" + name + ".yaml");
    const ControllerConfig c = load_controller_config(kConfigDir, r);
    EXPECT_DOUBLE_EQ(c.mpc.body.mass_kg, r.total_mass_kg()) << name;
    EXPECT_GT(c.mpc.f_max_N, r.total_mass_kg() * r.gravity_mps2 / 2) << name << ": a trot's two feet carry it";
  }
}

// The step limit follows the leg (docs/robot.md): every robot's footholds.max_step_from_hip_m is
// the same fraction of its leg's horizontal reach at the nominal body height as Cheetah 3's shared
// 0.30 m. The reach is sqrt(l^2 - h^2), l the hip-to-foot distance at the knee's least bend.
double horizontal_reach_m(const RobotModel& r) {
  const double a = r.thigh_m, b = r.shank_m, knee = r.q_min_rad[0].z();
  const double l = std::sqrt(a * a + b * b + 2.0 * a * b * std::cos(knee));
  return std::sqrt(l * l - r.nominal_body_height_m * r.nominal_body_height_m);
}

TEST(ControllerFile, StepLimitIsTheSameFractionOfEveryLegsReach) {
  const RobotModel cheetah3 = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  const double fraction = load_controller_config(kConfigDir, cheetah3).footholds.max_step_from_hip_m /
                          horizontal_reach_m(cheetah3);
  EXPECT_NEAR(fraction, 0.578, 0.001);
  for (const char* name : {"mini_cheetah", "go2"}) {
    const RobotModel r = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/" + name + ".yaml");
    const double step_m = load_controller_config(kConfigDir, r).footholds.max_step_from_hip_m;
    EXPECT_NEAR(step_m, fraction * horizontal_reach_m(r), 0.005) << name;
    EXPECT_LT(step_m, horizontal_reach_m(r)) << name << ": a foothold the leg can reach";
  }
}

// Gait timing follows the robot's height by the Froude rule: Cheetah 3 (the reference) runs
// gaits.yaml as written, a smaller robot every period x sqrt(h / 0.45 m), horizon steps kept; the
// entry speeds by the same rule (speeds x sqrt(h / 0.45 m), yaw rates / sqrt(h / 0.45 m)).
TEST(ControllerFile, GaitPeriodsScaleWithTheRobotsHeight) {
  const ControllerConfig shared = load_controller_config(kConfigDir);
  const RobotModel cheetah3 = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  const RobotModel mini = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/mini_cheetah.yaml");
  const ControllerConfig c3 = load_controller_config(kConfigDir, cheetah3);
  const ControllerConfig mc = load_controller_config(kConfigDir, mini);
  const double scale = std::sqrt(mini.nominal_body_height_m / 0.45);
  EXPECT_NEAR(scale, 0.80, 0.01);
  for (int g = 0; g < kNumGaits; ++g) {
    EXPECT_EQ(c3.gaits[g].period_s, shared.gaits[g].period_s);
    EXPECT_DOUBLE_EQ(mc.gaits[g].period_s, shared.gaits[g].period_s * scale);
    EXPECT_EQ(mc.gaits[g].horizon_steps, shared.gaits[g].horizon_steps);
    EXPECT_EQ(mc.gaits[g].stance_fractions, shared.gaits[g].stance_fractions);
    EXPECT_EQ(c3.gaits[g].entry_max_vx_mps, shared.gaits[g].entry_max_vx_mps);
    EXPECT_EQ(c3.gaits[g].entry_max_yaw_rate_dps, shared.gaits[g].entry_max_yaw_rate_dps);
    EXPECT_DOUBLE_EQ(mc.gaits[g].entry_max_vx_mps, shared.gaits[g].entry_max_vx_mps * scale);
    EXPECT_DOUBLE_EQ(mc.gaits[g].entry_max_vy_mps, shared.gaits[g].entry_max_vy_mps * scale);
    EXPECT_DOUBLE_EQ(mc.gaits[g].entry_max_yaw_rate_dps, shared.gaits[g].entry_max_yaw_rate_dps / scale);
  }
  // a robot so small that a gait's MPC step leaves [0.01, 0.1] s is named as the cause
  RobotModel tiny = mini;
  tiny.nominal_body_height_m = 0.03;
  try {
    load_controller_config(kConfigDir, tiny);
    ADD_FAILURE() << "no error";
  } catch (const YamlError& e) {
    EXPECT_EQ(e.field(), "nominal_stance.body_height_m");
    EXPECT_NE(e.problem().find("MPC step"), std::string::npos) << e.what();
  }
}

// A bad `controller:` setting of a robot file is the robot file's error, under controller.<key>;
// a bad scenario override stays the override's.
TEST(ControllerFile, BadRobotSettingsNameTheRobotFile) {
  RobotModel robot = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  auto error = [&](const std::map<std::string, std::string>& overrides) -> std::string {
    try {
      load_controller_config(kConfigDir, robot, overrides);
    } catch (const YamlError& e) {
      return e.file() + " | " + e.field() + " | " + e.problem();
    }
    return "no error";
  };
  const std::string file = robot.source_path;
  robot.controller_settings["mpc.mu"] = "-1";
  EXPECT_EQ(error({}), file + " | controller.mpc.mu | expected a number > 0, got -1");
  robot.controller_settings.erase("mpc.mu");
  robot.controller_settings["mpc.bogus"] = "1";
  EXPECT_NE(error({}).find(file + " | controller.mpc.bogus | unknown key"), std::string::npos) << error({});
  robot.controller_settings.erase("mpc.bogus");
  EXPECT_NE(error({{"mpc.mu", "0"}}).find("controller.yaml | mpc.mu | expected a number > 0"), std::string::npos)
      << error({{"mpc.mu", "0"}});
  robot.controller_settings["mpc.f_max_N"] = "5";
  EXPECT_EQ(error({}), file + " | controller.mpc.f_max_N | expected a number >= f_min_N (10)");
  // legs too weak for f_min_N, with f_max_N left to the robot
  robot.controller_settings.erase("mpc.f_max_N");
  robot.joint_torque_limit_Nm = Vec3::Constant(1.0);
  EXPECT_NE(error({}).find(file + " | controller.mpc.f_max_N | the legs hold only"), std::string::npos) << error({});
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
