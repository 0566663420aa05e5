#pragma once
// The operator's command (scenario file, keyboard, gamepad) as the controller receives it each
// tick, before its rate limits (src/cmpc/plan/command_filter.hpp). On the ground floor
// (src/cmpc/common): the scenario, the viewer's teleop, the planner and the controller share it.
#include "cmpc/common/gait_id.hpp"

namespace cmpc {

/// Velocities in the heading frame (the yaw-only frame of the trunk: x forward, y left).
struct OperatorCommand {
  GaitId gait = GaitId::kStand;
  double vx_mps = 0.0;           ///< forward, heading frame
  double vy_mps = 0.0;           ///< left, heading frame
  double yaw_rate_radps = 0.0;   ///< about world z
  double body_height_m = 0.45;   ///< trunk COM height above the ground
  double swing_height_m = 0.10;  ///< apex of the swing foot above its lift-off/touch-down line
  double stance_width_m = 0.0;   ///< left-right foot spacing; 0 = the robot's nominal
};

}  // namespace cmpc
