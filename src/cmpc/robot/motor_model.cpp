#include "cmpc/robot/motor_model.hpp"

#include <algorithm>
#include <cmath>

namespace cmpc {

double joint_stall_torque_Nm(const RobotModel& robot, int joint) {
  return robot.torque_constant_Nm_per_A * robot.bus_voltage_V / robot.resistance_ohm * robot.gear_ratio[joint];
}

double available_joint_torque_Nm(const RobotModel& robot, int joint, double dq_radps, double direction) {
  const double stall = joint_stall_torque_Nm(robot, joint);
  double line = stall;
  if (direction * dq_radps > 0.0) line = stall * (1.0 - std::abs(dq_radps) / robot.joint_velocity_limit_radps[joint]);
  return std::clamp(line, 0.0, robot.joint_torque_limit_Nm[joint]);
}

double limit_joint_torque_Nm(const RobotModel& robot, int joint, double tau_cmd_Nm, double dq_radps) {
  if (!std::isfinite(tau_cmd_Nm)) return 0.0;
  const double direction = tau_cmd_Nm >= 0.0 ? 1.0 : -1.0;
  const double available = available_joint_torque_Nm(robot, joint, dq_radps, direction);
  return direction * std::min(std::abs(tau_cmd_Nm), available);
}

Vec12 limit_joint_torques(const RobotModel& robot, const Vec12& tau_cmd_Nm, const Vec12& dq_radps) {
  Vec12 out;
  for (int i = 0; i < kNumJoints; ++i) out[i] = limit_joint_torque_Nm(robot, i % kJointsPerLeg, tau_cmd_Nm[i], dq_radps[i]);
  return out;
}

}  // namespace cmpc
