// robots/cheetah3.yaml loads, matches the data sheet (the sources in docs/robot.md) and rejects
// bad files with a message naming the field.
#include "cmpc/robot/robot_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/robot/leg_model.hpp"
#include "cmpc/config/yaml_error.hpp"

namespace cmpc {
namespace {

const std::string kRobotYaml = std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml";

TEST(RobotModel, LoadsTheDataSheetValues) {
  const RobotModel r = load_robot_model(kRobotYaml);
  EXPECT_EQ(r.name, "cheetah3");
  EXPECT_NEAR(r.total_mass_kg(), 47.4, 0.01);
  EXPECT_DOUBLE_EQ(r.trunk_mass_kg, 26.6);
  EXPECT_EQ(r.joint_torque_limit_Nm, Vec3::Constant(250.0));
  EXPECT_EQ(r.joint_velocity_limit_radps, Vec3::Constant(21.0));
  EXPECT_NEAR(r.thigh_m + r.shank_m, 0.687, 1e-12);
  EXPECT_EQ(r.p_abad_body_m[kFrontRight], Vec3(0.3, -0.128, 0.0));
  EXPECT_EQ(r.p_abad_body_m[kHindLeft], Vec3(-0.3, 0.128, 0.0));
  // the rotors ride on the ab/ad link: 1.645 + 2 x 0.5267 kg
  EXPECT_NEAR(r.link_inertial[0][kAbad].mass_kg, 1.645 + 2 * 0.5267, 1e-12);
  EXPECT_LT(r.link_inertial[0][kAbad].com_m.y(), 0.0);  // right leg mirrored
  EXPECT_GT(r.link_inertial[1][kAbad].com_m.y(), 0.0);
}

TEST(RobotModel, NominalStanceIsAtTheNominalHeight) {
  const RobotModel r = load_robot_model(kRobotYaml);
  EXPECT_DOUBLE_EQ(r.nominal_body_height_m, 0.45);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = nominal_joint_angles(r, leg);
    const Vec3 p = foot_position_body(r, leg, q);
    EXPECT_NEAR(p.z() - r.foot_radius_m, -0.45, 1e-9);  // sphere bottom on the ground
    EXPECT_NEAR(p.x(), leg_front_sign(leg) * 0.3, 1e-9);
    EXPECT_NEAR(p.y(), leg_side_sign(leg) * 0.173, 1e-9);
    // the data sheet's "roughly hip -0.8, knee 1.6" (for a slightly higher stance), knee backward
    EXPECT_NEAR(q[kAbad], 0.0, 1e-9);
    EXPECT_NEAR(q[kHip], -0.9, 0.1);
    EXPECT_NEAR(q[kKnee], 1.8, 0.2);
  }
}

std::string write_variant(const std::string& from, const std::string& to, const std::string& name) {
  std::ifstream in(kRobotYaml);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(RobotModel, BadFilesNameTheField) {
  auto message = [](const std::string& path) {
    try {
      load_robot_model(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/nonexistent/robot.yaml").find("no such file"), std::string::npos);
  const std::string neg = write_variant("thigh_m: 0.342", "thigh_m: -0.342", "cmpc_robot_neg.yaml");
  EXPECT_NE(message(neg).find("`leg.thigh_m`"), std::string::npos) << message(neg);
  const std::string typo = write_variant("shank_m: 0.345", "shank_m: 0.345\n  shank_mm: 1", "cmpc_robot_typo.yaml");
  EXPECT_NE(message(typo).find("`leg.shank_mm`: unknown key"), std::string::npos) << message(typo);
  const std::string type = write_variant("mass_kg: 26.6", "mass_kg: heavy", "cmpc_robot_type.yaml");
  EXPECT_NE(message(type).find("`trunk.mass_kg`: expected a number, got 'heavy'"), std::string::npos)
      << message(type);
}

// A non-scalar key (`[1, 2]: 3`) is bad input in this file, at its line, with the field named: it
// used to escape as yaml-cpp's TypedBadConversion and be reported against the scenario file.
TEST(RobotModel, NonScalarKeyNamesTheRobotFileLineAndField) {
  auto error = [](const std::string& path) -> std::string {
    try {
      load_robot_model(path);
    } catch (const YamlError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("not a YamlError: ") + e.what();
    }
    return "no error";
  };
  std::ifstream in(kRobotYaml);
  int line = 0;
  for (std::string l; std::getline(in, l);) {
    ++line;
    if (l.find("mass_kg: 26.6") != std::string::npos) break;
  }
  const std::string nested = write_variant("mass_kg: 26.6", "mass_kg: 26.6\n  [1, 2]: 3", "cmpc_robot_key.yaml");
  EXPECT_EQ(error(nested).rfind(nested + ":" + std::to_string(line + 1) + ": field `trunk.[1, 2]`: expected a name as the key (one of: mass_kg", 0), 0u)
      << error(nested);
  const std::string top = std::string(CMPC_SOURCE_DIR) + "/tests/data/robots/non_scalar_key.yaml";
  EXPECT_EQ(error(top).rfind(top + ":4: field `[1, 2]`: expected a name as the key (one of: name, ", 0), 0u)
      << error(top);
  const std::string map_key = write_variant("\ntrunk:", "\n{a: 1}: 2\ntrunk:", "cmpc_robot_map_key.yaml");
  EXPECT_NE(error(map_key).find("field `{a: 1}`: expected a name as the key"), std::string::npos) << error(map_key);
}

std::string load_error(const std::string& path) {
  try {
    load_robot_model(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// Cheetah 3's file leaves the optional keys out: today's behaviour (COM at the body origin, foot on
// the shank axis, one hip range for every leg, the same limits on every joint).
TEST(RobotModel, OptionalKeysDefaultToCheetah3sBehaviour) {
  const RobotModel r = load_robot_model(kRobotYaml);
  EXPECT_EQ(r.trunk_com_body_m, Vec3::Zero());
  EXPECT_EQ(r.foot_offset_m, Vec3::Zero());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_EQ(r.q_min_rad[leg], Vec3(-1.0, -3.1, 0.0)) << leg;
    EXPECT_EQ(r.q_max_rad[leg], Vec3(1.0, 3.1, 2.95)) << leg;
    EXPECT_EQ(foot_from_knee_m(r, leg), Vec3(0.0, 0.0, -0.345)) << leg;
  }
}

TEST(RobotModel, PerJointLimitsHindHipRangeAndMirroredAbadRange) {
  std::string path = write_variant("joint_torque_limit_Nm: [250.0, 250.0, 250.0]", "joint_torque_limit_Nm: [20, 21, 40]",
                                   "cmpc_robot_limits.yaml");
  const RobotModel limits = load_robot_model(path);
  EXPECT_EQ(limits.joint_torque_limit_Nm, Vec3(20.0, 21.0, 40.0));
  path = write_variant("abad: [-1.0, 1.0]", "abad: [-0.5, 1.0]\n    hip_hind: [-4.5, 0.5]", "cmpc_robot_ranges.yaml");
  const RobotModel r = load_robot_model(path);
  EXPECT_EQ(r.q_min_rad[kFrontLeft], Vec3(-0.5, -3.1, 0.0));
  EXPECT_EQ(r.q_max_rad[kFrontLeft], Vec3(1.0, 3.1, 2.95));
  EXPECT_EQ(r.q_min_rad[kFrontRight], Vec3(-1.0, -3.1, 0.0));   // ab/ad mirrored: [-max, -min]
  EXPECT_EQ(r.q_max_rad[kFrontRight], Vec3(0.5, 3.1, 2.95));
  EXPECT_EQ(r.q_min_rad[kHindLeft], Vec3(-0.5, -4.5, 0.0));     // the hind hip range
  EXPECT_EQ(r.q_max_rad[kHindRight], Vec3(0.5, 0.5, 2.95));
  path = write_variant("abad: [-1.0, 1.0]", "abad: [-1.0, 1.0]\n    hip_hind: [0.5, -4.5]", "cmpc_robot_bad_range.yaml");
  EXPECT_NE(load_error(path).find("`joints.range_rad.hip_hind`: expected [min, max] with min <= max"), std::string::npos)
      << load_error(path);
  path = write_variant("joint_torque_limit_Nm: [250.0, 250.0, 250.0]", "joint_torque_limit_Nm: 250",
                       "cmpc_robot_scalar_limit.yaml");
  EXPECT_NE(load_error(path).find("`motor.joint_torque_limit_Nm`"), std::string::npos) << load_error(path);
}

// The foot offset (Mini Cheetah's foot 4 mm outboard, Go2's 2 mm behind the shank axis): forward
// kinematics puts the foot there, and the IK inverts it on both sides.
TEST(RobotModel, FootOffsetMovesTheFootAndTheIkInvertsIt) {
  const std::string path = write_variant("shank_m: 0.345", "shank_m: 0.345\n  foot_offset_m: [-0.02, 0.01, 0.005]",
                                         "cmpc_robot_foot.yaml");
  const RobotModel r = load_robot_model(path);
  EXPECT_EQ(r.foot_offset_m, Vec3(-0.02, 0.01, 0.005));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double side = leg_side_sign(leg);
    // q = 0: straight down, the offset added (y mirrored)
    const Vec3 p0 = foot_position_body(r, leg, Vec3::Zero());
    const Vec3 expected = r.p_abad_body_m[leg] + Vec3(-0.02, side * (0.045 + 0.01), -(0.342 + 0.345) + 0.005);
    EXPECT_NEAR((p0 - expected).norm(), 0.0, 1e-12) << leg;
    for (const Vec3& q : {Vec3(0.1, -0.8, 1.5), Vec3(-0.2, -0.3, 0.6), Vec3(0.0, 0.4, 2.0)}) {
      Vec3 q_ik;
      ASSERT_TRUE(inverse_kinematics(r, leg, foot_position_body(r, leg, q), q_ik)) << leg;
      EXPECT_NEAR((q_ik - q).norm(), 0.0, 1e-9) << leg << " " << q.transpose();
    }
  }
}

}  // namespace
}  // namespace cmpc
