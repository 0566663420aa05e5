// Scenario files: every documented field is read; bad input (tests/data/scenarios/*.yaml, each
// naming the expected field and message in its header) is rejected with the field named; --set.
#include "cmpc/config/scenario_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cmpc/config/reader.hpp"
#include "cmpc/scenario/runner.hpp"

namespace cmpc::scenario {
namespace {

const std::string kRoot = CMPC_SOURCE_DIR;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

const char* kFull = R"(
name: trot-kick
description: Kicked sideways while trotting
robot: cheetah3
duration_s: 8
seed: 7
estimator: ground_truth
robot_overrides: {payload_kg: 5, joint_velocity_limit_radps: 30, joint_torque_limit_Nm: 200, sensor_noise_scale: 0}
controller_overrides: {standup: {duration_s: 1.2}}
terrain:
  friction: 0.6
  features:
    - {type: slope, angle_deg: 10, start_x_m: 2.0, length_m: 4.0}
    - {type: stairs, steps: 4, rise_m: 0.17, run_m: 0.30, start_x_m: 1.5, width_m: 1.5, descend: true}
    - {type: debris, count: 15, size_m: [0.03, 0.10], region_m: [1.5, 4.0, -0.6, 0.6], seed: 3}
    - {type: rough, amplitude_m: 0.03, region_m: [0, 10, -2, 2], seed: 4}
initial: standing
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, gait: trot}
  - {t_s: 3.0, vx_mps: 1.0, ramp_s: 1.0}
  - {t_s: 6.0, vy_mps: 0.0, yaw_rate_dps: 0, body_height_m: 0.45, swing_height_m: 0.10, stance_width_m: 0.3}
disturbances:
  - {t_s: 4.0, type: push, force_N: [0, 900, 0], duration_s: 0.1, point_body_m: [0, 0, 0]}
expect:
  no_fall: true
  max_abs_roll_deg: 10
  max_abs_pitch_deg: 10
  windows:
    - {from_s: 6, to_s: 8, vx_mps: [0.9, 1.1], vy_mps: [-0.1, 0.1], z_m: [0.4, 0.5], yaw_rate_dps: [-5, 5]}
  min_x_m: 3.0
  min_z_m: 0.5
  final_yaw_deg: [-10, 10]
)";

TEST(ScenarioLoader, ReadsEveryDocumentedField) {
  const Scenario s = load_scenario(write_temp("cmpc_full.yaml", kFull));
  EXPECT_EQ(s.name, "trot-kick");
  EXPECT_EQ(s.robot_path, kRoot + "/robots/cheetah3.yaml");
  EXPECT_DOUBLE_EQ(s.duration_s, 8.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.estimator, EstimatorChoice::kGroundTruth);
  EXPECT_DOUBLE_EQ(s.robot_overrides.payload_kg, 5.0);
  EXPECT_DOUBLE_EQ(*s.robot_overrides.joint_velocity_limit_radps, 30.0);
  EXPECT_DOUBLE_EQ(*s.robot_overrides.joint_torque_limit_Nm, 200.0);
  EXPECT_EQ(s.controller_overrides.at("standup.duration_s"), "1.2");
  EXPECT_DOUBLE_EQ(s.terrain.friction, 0.6);
  ASSERT_EQ(s.terrain.features.size(), 4u);
  EXPECT_EQ(s.terrain.features[1].type, sim::TerrainFeatureType::kStairs);
  EXPECT_TRUE(s.terrain.features[1].descend);
  EXPECT_DOUBLE_EQ(s.terrain.features[1].width_m, 1.5);
  EXPECT_EQ(s.terrain.features[2].count, 15);
  EXPECT_EQ(s.terrain.features[3].seed, 4u);
  EXPECT_FALSE(s.initial_lying);
  ASSERT_EQ(s.commands.size(), 4u);
  EXPECT_EQ(*s.commands[1].gait, GaitId::kTrot);
  EXPECT_DOUBLE_EQ(s.commands[2].ramp_s, 1.0);
  EXPECT_DOUBLE_EQ(*s.commands[3].stance_width_m, 0.3);
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_DOUBLE_EQ(s.disturbances[0].force_N.y(), 900.0);
  EXPECT_TRUE(s.expect.no_fall);
  ASSERT_EQ(s.expect.windows.size(), 1u);
  EXPECT_DOUBLE_EQ((*s.expect.windows[0].vx_mps)[1], 1.1);
  EXPECT_DOUBLE_EQ((*s.expect.windows[0].z_m)[0], 0.4);
  EXPECT_DOUBLE_EQ(*s.expect.min_z_m, 0.5);
  EXPECT_DOUBLE_EQ((*s.expect.final_yaw_deg)[0], -10.0);
}

TEST(ScenarioLoader, SetOverridesFields) {
  const std::string path = write_temp("cmpc_full2.yaml", kFull);
  const Scenario s = load_scenario(path, {"duration_s=3", "commands[2].vx_mps=0.5", "terrain.friction=0.4",
                                          "robot_overrides.payload_kg=0", "expect.windows[0].z_m=[0.3, 0.6]",
                                          "controller_overrides.standup.kp_Nm_per_rad=500"});
  EXPECT_DOUBLE_EQ(s.duration_s, 3.0);
  EXPECT_DOUBLE_EQ(*s.commands[2].vx_mps, 0.5);
  EXPECT_DOUBLE_EQ(s.terrain.friction, 0.4);
  EXPECT_DOUBLE_EQ(s.robot_overrides.payload_kg, 0.0);
  EXPECT_DOUBLE_EQ((*s.expect.windows[0].z_m)[1], 0.6);
  EXPECT_EQ(s.controller_overrides.at("standup.kp_Nm_per_rad"), "500");
  auto field_of = [&](const std::string& assignment) {
    try {
      load_scenario(path, {assignment});
    } catch (const YamlError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of("durationz=3"), "durationz");
  EXPECT_EQ(field_of("commands[9].vx_mps=1"), "commands[9].vx_mps");
  EXPECT_EQ(field_of("duration_s=abc"), "duration_s");
  EXPECT_EQ(field_of("terrain.features[0].angle_deg=x"), "terrain.features[0].angle_deg");
}

// --set KEY[n]=... with n the list's length appends an entry: a copy of the last one (commands),
// or an empty mapping when the list is empty or absent (disturbances), filled field by field.
TEST(ScenarioLoader, SetAppendsAListEntry) {
  const std::string path = write_temp("cmpc_full3.yaml", kFull);
  const Scenario base = load_scenario(path);
  const std::size_t n = base.commands.size();
  const std::string i = std::to_string(n);
  const Scenario s = load_scenario(path, {"commands[" + i + "].t_s=9", "commands[" + i + "].vx_mps=0.25",
                                          "disturbances=[]", "disturbances[0].t_s=2", "disturbances[0].type=push",
                                          "disturbances[0].force_N=[0, 50, 0]", "disturbances[0].duration_s=0.1"});
  ASSERT_EQ(s.commands.size(), n + 1);
  EXPECT_DOUBLE_EQ(s.commands[n].t_s, 9.0);
  EXPECT_DOUBLE_EQ(*s.commands[n].vx_mps, 0.25);
  EXPECT_EQ(s.commands[n].vy_mps, base.commands[n - 1].vy_mps);  // the rest copied from the last entry
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_DOUBLE_EQ(s.disturbances[0].force_N.y(), 50.0);
  // an index beyond the end is still an error, named by the --set argument
  try {
    load_scenario(path, {"commands[" + std::to_string(n + 1) + "].vx_mps=1"});
    ADD_FAILURE() << "no error";
  } catch (const YamlError& e) {
    EXPECT_NE(std::string(e.what()).find("an index equal to that count appends one"), std::string::npos) << e.what();
  }
  // a bad value given with --set names the argument instead of a line of the file
  try {
    load_scenario(path, {"commands[0].vx_mps=1e9"});
    ADD_FAILURE() << "no error";
  } catch (const YamlError& e) {
    EXPECT_EQ(e.file(), path + " (--set 'commands[0].vx_mps=1e9')");
    EXPECT_EQ(e.line(), -1);
    EXPECT_EQ(e.field(), "commands[0].vx_mps");
  }
}

/// The `# field:` and `# message:` header lines of a bad-input file.
std::pair<std::string, std::string> expected_error(const std::string& path) {
  std::ifstream in(path);
  std::string line, field, message;
  while (std::getline(in, line)) {
    if (line.rfind("# field:", 0) == 0) field = line.size() > 9 ? line.substr(9) : "";
    if (line.rfind("# message:", 0) == 0) message = line.substr(11);
  }
  return {field, message};
}

// A non-scalar key is reported in the scenario file, at its line, with its YAML path (it used to
// escape as yaml-cpp's TypedBadConversion: exit 1, no field).
TEST(ScenarioLoader, NonScalarKeyNamesTheLineAndField) {
  auto error = [](const std::string& path) -> std::string {
    try {
      load_scenario(path);
    } catch (const YamlError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("not a YamlError: ") + e.what();
    }
    return "no error";
  };
  const std::string top = kRoot + "/tests/data/scenarios/non_scalar_key.yaml";
  EXPECT_EQ(error(top).rfind(top + ":4: field `[1, 2]`: expected a name as the key (one of: name, ", 0), 0u) << error(top);
  const std::string nested = kRoot + "/tests/data/scenarios/nested_non_scalar_key.yaml";
  EXPECT_EQ(error(nested).rfind(nested + ":6: field `terrain.{a: 1}`: expected a name as the key (one of: friction", 0), 0u)
      << error(nested);
  const std::string overrides = kRoot + "/tests/data/scenarios/override_non_scalar_key.yaml";
  EXPECT_EQ(error(overrides).rfind(overrides + ":5: field `controller_overrides.[1]`: expected a name", 0), 0u)
      << error(overrides);
  const std::string deep = write_temp("cmpc_deep_key.yaml", "name: x\nduration_s: 1\ncontroller_overrides:\n  mpc:\n    {q: 1}: 2\n");
  EXPECT_EQ(error(deep).rfind(deep + ":5: field `controller_overrides.mpc.{q: 1}`: expected a name", 0), 0u)
      << error(deep);
  const std::string command = write_temp("cmpc_command_key.yaml", "name: x\nduration_s: 1\ncommands:\n  - {t_s: 0, [a]: 1}\n");
  EXPECT_NE(error(command).find(":4: field `commands[0].[a]`: expected a name as the key (one of: t_s"), std::string::npos)
      << error(command);
}

// With several controller overrides, a bad one is named, not the first in order.
TEST(ScenarioLoader, BadOverrideAmongSeveralIsNamed) {
  const std::string path = write_temp("cmpc_two_overrides.yaml",
                                      "name: x\nduration_s: 1\ncontroller_overrides:\n  footholds: {centripetal_gain: 1.0}\n"
                                      "  mpc: {weights: \"{[1]: 2}\"}\n");
  std::string field = "no error", message;
  try {
    run_scenario(load_scenario(path), RunOptions{});
  } catch (const YamlError& e) {
    field = e.field();
    message = e.what();
  }
  EXPECT_EQ(field, "controller_overrides.mpc.weights") << message;
  EXPECT_NE(message.find("field `mpc.weights.[1]`: expected a name as the key (one of: theta, p, omega, v)"), std::string::npos) << message;
}

// A yaml-cpp exception that a reader failed to prevent still becomes bad input in the right file.
TEST(ScenarioLoader, EscapedYamlExceptionsBecomeYamlErrors) {
  const YAML::Node list = YAML::Load("[1, 2]");
  try {
    (void)list.as<std::string>();
    FAIL() << "yaml-cpp converted a list to a string";
  } catch (const YAML::Exception& e) {
    const YamlError err = yaml_error_from(e, "some/file.yaml");
    EXPECT_EQ(err.file(), "some/file.yaml");
    EXPECT_TRUE(err.unchecked());  // the strict fuzzer's mark
    EXPECT_FALSE(YamlError("f.yaml", "robot", "(yaml-cpp: quoted from the input)").unchecked());
    EXPECT_EQ(std::string(err.what()).rfind("some/file.yaml:1: unexpected YAML content (yaml-cpp: ", 0), 0u) << err.what();
  }
}

TEST(ScenarioLoader, EveryBadInputFileNamesItsField) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/tests/data/scenarios")) {
    const std::string path = entry.path().string();
    const auto [field, message] = expected_error(path);
    ASSERT_FALSE(message.empty()) << path << " has no '# message:' header";
    std::string got_field = "no error", got_message;
    try {
      const Scenario s = load_scenario(path);
      run_scenario(s, RunOptions{});  // some errors (controller overrides) only show when the run is set up
    } catch (const YamlError& e) {
      got_field = e.field();
      got_message = e.what();
    }
    EXPECT_EQ(got_field, field) << path << ": " << got_message;
    EXPECT_NE(got_message.find(message), std::string::npos) << path << ": " << got_message;
    EXPECT_NE(got_message.find(path), std::string::npos) << path << ": " << got_message;
    ++files;
  }
  EXPECT_GE(files, 20);
}

// load_scenario_text (the Python module's dict scenarios): the same reader as a file, the given
// name in every message, the same --set assignments, and a relative robot path against its folder.
TEST(ScenarioLoader, TextLoadsLikeTheFile) {
  const std::string path = write_temp("cmpc_text_scenario.yaml", kFull);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Scenario from_file = load_scenario(path, {"duration_s=3"});
  const Scenario from_text = load_scenario_text(text, "<dict>", {"duration_s=3"});
  EXPECT_EQ(from_text.file, "<dict>");
  EXPECT_EQ(from_text.name, from_file.name);
  EXPECT_EQ(from_text.duration_s, 3.0);
  EXPECT_EQ(from_text.robot_path, from_file.robot_path);
  EXPECT_EQ(from_text.commands.size(), from_file.commands.size());
  EXPECT_EQ(from_text.controller_overrides, from_file.controller_overrides);
  try {
    load_scenario_text("name: x\nduration_s: fast\n", "<dict>");
    FAIL() << "expected a YamlError";
  } catch (const YamlError& e) {
    EXPECT_EQ(e.file(), "<dict>");
    EXPECT_EQ(e.field(), "duration_s");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("<dict>:2: field `duration_s`"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario_text("name: [x\n", "<dict>"), YamlError);
  EXPECT_THROW(load_scenario_text("- 1\n", "<dict>"), YamlError);
}

}  // namespace
}  // namespace cmpc::scenario
