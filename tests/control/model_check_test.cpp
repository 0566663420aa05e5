// The controller's model against the robot (control/model_check.hpp): Cheetah 3 with the paper's
// Table I body is within the margin; a body mass off by a unit slip or more than 15% warns.
#include "cmpc/control/model_check.hpp"

#include <gtest/gtest.h>

#include "cmpc/config/robot_file.hpp"
#include "support/production_config.hpp"

namespace cmpc {
namespace {

const RobotModel& cheetah3() {
  static const RobotModel r = load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml");
  return r;
}

TEST(ModelCheck, Cheetah3WithTableOneIsConsistent) {
  const double robot_kg = cheetah3().total_mass_kg();
  EXPECT_NEAR(robot_kg, 47.4, 0.1);  // trunk 26.6, 4 x 3.62 links, 12 x 0.527 rotors
  EXPECT_TRUE(model_mismatch_warnings(cheetah3(), test::production_config()).empty());
}

TEST(ModelCheck, AMassOffByMoreThanTheMarginWarns) {
  ControllerConfig c = test::production_config();
  const double robot_kg = cheetah3().total_mass_kg();
  c.mpc.body.mass_kg = robot_kg * (1.0 + kMpcMassWarnFraction) + 0.01;
  const auto w = model_mismatch_warnings(cheetah3(), c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("mpc.mass_kg"), std::string::npos) << w[0];
  c.mpc.body.mass_kg = robot_kg * (1.0 - kMpcMassWarnFraction) + 0.01;  // just inside
  EXPECT_TRUE(model_mismatch_warnings(cheetah3(), c).empty());
  c.mpc.body.mass_kg = 0.043;  // grams read as kilograms the other way round
  EXPECT_EQ(model_mismatch_warnings(cheetah3(), c).size(), 1u);
}

}  // namespace
}  // namespace cmpc
