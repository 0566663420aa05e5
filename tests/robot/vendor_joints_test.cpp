// The vendor joint maps of the robot files: a round trip returns our vector, and hand-checked
// entries put each of our joints where the vendor's SDK expects it, with its sign.
#include "cmpc/robot/vendor_joints.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cmpc/common/robot_io.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {
namespace {

const std::string kRobots = std::string(CMPC_SOURCE_DIR) + "/robots/";

Vec12 sample_vector() {
  Vec12 q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = 0.1 * (i + 1) * (i % 2 == 0 ? 1.0 : -1.0);
  return q;
}

TEST(VendorJoints, EveryRobotFilesMapIsValidAndRoundTrips) {
  for (const auto& e : std::filesystem::directory_iterator(kRobots)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const RobotModel r = load_robot_model(e.path().string());
    EXPECT_TRUE(is_valid(r.vendor));
    const Vec12 q = sample_vector();
    EXPECT_EQ(joint_angles_from_vendor(r.vendor, joint_angles_to_vendor(r.vendor, q)), q);
    EXPECT_EQ(joint_rates_from_vendor(r.vendor, joint_rates_to_vendor(r.vendor, q)), q);
    EXPECT_EQ(joint_angles_to_vendor(r.vendor, joint_angles_from_vendor(r.vendor, q)), q);
  }
}

// Go2 (Unitree SDK JointIndex 0 FR_hip .. 11 RL_calf): our stance (0, -0.9, 1.8) per leg is
// Unitree's home keyframe (0, 0.9, -1.8); the ab/ad sign is kept.
TEST(VendorJoints, Go2sSdkOrderAndSigns) {
  const RobotModel r = load_robot_model(kRobots + "go2.yaml");
  EXPECT_EQ(r.vendor.name, "unitree_sdk2");
  Vec12 q = Vec12::Zero();
  q[joint_index(kFrontRight, kAbad)] = 0.1;    // FR ab/ad, left-positive
  q[joint_index(kFrontRight, kHip)] = -0.9;    // FR hip, foot behind
  q[joint_index(kHindLeft, kKnee)] = 1.8;      // HL knee
  q[joint_index(kHindRight, kHip)] = -1.0;     // HR hip
  const Vec12 v = joint_angles_to_vendor(r.vendor, q);
  EXPECT_DOUBLE_EQ(v[0], 0.1);    // FR_hip
  EXPECT_DOUBLE_EQ(v[1], 0.9);    // FR_thigh
  EXPECT_DOUBLE_EQ(v[11], -1.8);  // RL_calf
  EXPECT_DOUBLE_EQ(v[7], 1.0);    // RR_thigh
  EXPECT_EQ((v.array() != 0.0).count(), 4);
  Vec12 tau = Vec12::Zero();
  tau[joint_index(kFrontLeft, kKnee)] = 20.0;
  EXPECT_DOUBLE_EQ(joint_rates_to_vendor(r.vendor, tau)[5], -20.0);  // FL_calf
}

TEST(VendorJoints, MitsOrderAndSignsAreOurs) {
  for (const char* name : {"cheetah3.yaml", "mini_cheetah.yaml"}) {
    const RobotModel r = load_robot_model(kRobots + name);
    EXPECT_EQ(r.vendor.name, "mit_cheetah_software");
    EXPECT_EQ(joint_angles_to_vendor(r.vendor, sample_vector()), sample_vector()) << name;
  }
}

// A map that reorders legs (MuJoCo Menagerie's FL, FR, RL, RR) and offsets a joint.
TEST(VendorJoints, ReorderedLegsAndOffsets) {
  VendorJointMap m;
  m.leg_of_slot = {kFrontLeft, kFrontRight, kHindLeft, kHindRight};
  m.sign = Vec3(1.0, -1.0, -1.0);
  m.offset_rad = Vec3(0.0, 0.5, 0.0);
  ASSERT_TRUE(is_valid(m));
  Vec12 q = Vec12::Zero();
  q[joint_index(kFrontLeft, kHip)] = -0.9;
  q[joint_index(kHindRight, kKnee)] = 1.5;
  const Vec12 v = joint_angles_to_vendor(m, q);
  EXPECT_DOUBLE_EQ(v[1], 0.9 + 0.5);   // slot 0 = FL, its hip
  EXPECT_DOUBLE_EQ(v[4], 0.5);         // slot 1 = FR, hip at our 0: the offset
  EXPECT_DOUBLE_EQ(v[11], -1.5);       // slot 3 = HR, its knee
  EXPECT_NEAR((joint_angles_from_vendor(m, v) - q).norm(), 0.0, 1e-15);  // (0.9 + 0.5) - 0.5 rounds
  m.leg_of_slot = {0, 1, 1, 3};
  EXPECT_FALSE(is_valid(m));
  m.leg_of_slot = {0, 1, 2, 3};
  m.sign = Vec3(1.0, 0.5, 1.0);
  EXPECT_FALSE(is_valid(m));
}

TEST(VendorJoints, BadMapsNameTheField) {
  auto message = [](const std::string& from, const std::string& to) {
    std::ifstream in(kRobots + "go2.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
    const std::string path = (std::filesystem::temp_directory_path() / "cmpc_vendor_bad.yaml").string();
    std::ofstream(path) << text;
    try {
      load_robot_model(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = message("leg_of_slot: [0, 1, 2, 3]", "leg_of_slot: [0, 1, 1, 3]");
  EXPECT_NE(m.find("`vendor.leg_of_slot`: expected a permutation of 0, 1, 2, 3"), std::string::npos) << m;
  m = message("leg_of_slot: [0, 1, 2, 3]", "leg_of_slot: [0, 1.5, 2, 3]");
  EXPECT_NE(m.find("`vendor.leg_of_slot`: expected whole numbers 0..3"), std::string::npos) << m;
  m = message("joint_sign: [1, -1, -1]", "joint_sign: [1, 0, -1]");
  EXPECT_NE(m.find("`vendor.joint_sign`: expected each sign +1 or -1"), std::string::npos) << m;
}

}  // namespace
}  // namespace cmpc
