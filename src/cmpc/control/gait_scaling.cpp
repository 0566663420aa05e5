#include "cmpc/control/gait_scaling.hpp"

#include <cmath>

namespace cmpc {

double gait_time_scale(const RobotModel& robot, const LocomotionParams& locomotion) {
  return std::sqrt(robot.nominal_body_height_m / locomotion.gait_reference_body_height_m);
}

void scale_gait_timing(const RobotModel& robot, ControllerConfig& config) {
  const double scale = gait_time_scale(robot, config.locomotion);  // 1 for Cheetah 3: x 1.0 is exact
  for (GaitParams& g : config.gaits) {
    g.period_s *= scale;
    g.entry_max_vx_mps *= scale;
    g.entry_max_vy_mps *= scale;
    g.entry_max_yaw_rate_dps /= scale;
  }
}

}  // namespace cmpc
