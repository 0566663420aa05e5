#include "cmpc/control/model_check.hpp"

#include <cmath>
#include <cstdio>

namespace cmpc {

std::vector<std::string> model_mismatch_warnings(const RobotModel& robot, const ControllerConfig& config) {
  std::vector<std::string> out;
  const double robot_kg = robot.total_mass_kg();
  const double mpc_kg = config.mpc.body.mass_kg;
  if (robot_kg > 0 && std::abs(mpc_kg - robot_kg) > kMpcMassWarnFraction * robot_kg) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "the MPC's model mass (mpc.mass_kg = %.3g kg) differs from the robot's total mass (%.3g kg) "
                  "by %.0f%%, more than %.0f%%",
                  mpc_kg, robot_kg, 100.0 * std::abs(mpc_kg - robot_kg) / robot_kg, 100.0 * kMpcMassWarnFraction);
    out.emplace_back(text);
  }
  return out;
}

}  // namespace cmpc
