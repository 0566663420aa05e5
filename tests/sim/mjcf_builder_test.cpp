// The generated MJCF: it compiles, has the data sheet's mass, and robots/cheetah3.xml is an
// up-to-date copy (regenerate it with CMPC_UPDATE_MJCF=1 build/cmpc_tests --gtest_filter=Mjcf*).
#include "cmpc/sim/mjcf_builder.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/sim/mujoco_model.hpp"

namespace cmpc::sim {
namespace {

const std::string kRoot = CMPC_SOURCE_DIR;

TEST(Mjcf, CompilesWithTheDataSheetMass) {
  const RobotModel robot = load_robot_model(kRoot + "/robots/cheetah3.yaml");
  ModelPtr m = load_model_from_xml(build_mjcf(robot, MjcfOptions{}));
  EXPECT_NEAR(mj_getTotalmass(m.get()), 47.4, 0.01);
  EXPECT_EQ(m->nu, 12);
  EXPECT_EQ(m->nv, 18);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int act = leg * 3 + j;
      const int jnt = m->actuator_trnid[2 * act];
      EXPECT_EQ(std::string(mj_id2name(m.get(), mjOBJ_JOINT, jnt)),
                std::string(kLegPrefix[leg]) + "_" + kJointSuffix[j]);
      EXPECT_EQ(m->jnt_qposadr[jnt], 7 + act);  // joint_index order after the free joint
      EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[jnt]], robot.armature_kgm2[j]);
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * act + 1], 250.0);
    }
}

TEST(Mjcf, PayloadAddsMass) {
  const RobotModel robot = load_robot_model(kRoot + "/robots/cheetah3.yaml");
  MjcfOptions o;
  o.payload_kg = 10.0;
  ModelPtr m = load_model_from_xml(build_mjcf(robot, o));
  EXPECT_NEAR(mj_getTotalmass(m.get()), 57.4, 0.01);
}

TEST(Mjcf, CheckedInCopyIsUpToDate) {
  const RobotModel robot = load_robot_model(kRoot + "/robots/cheetah3.yaml");
  const std::string xml = build_mjcf(robot, MjcfOptions{});
  const std::string path = kRoot + "/robots/cheetah3.xml";
  if (std::getenv("CMPC_UPDATE_MJCF") != nullptr) std::ofstream(path) << xml;
  std::ifstream in(path);
  const std::string on_disk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(on_disk, xml) << path << " is stale: run CMPC_UPDATE_MJCF=1 build/cmpc_tests --gtest_filter=Mjcf*";
}

}  // namespace
}  // namespace cmpc::sim
