#pragma once
// The joint actuators' torque limits: a torque clamp (joint_torque_limit_Nm[j]) and the torque-speed
// line of a voltage-limited motor. Used by the simulation to turn commanded into applied torque,
// and available to controllers that want to respect the same limits. No MuJoCo here.
#include "cmpc/math/types.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// Joint stall torque of joint type j (0 ab/ad, 1 hip, 2 knee) from the motor constants:
/// K_t * V_bus / R * gear (the torque at zero speed with the full bus voltage across the winding).
double joint_stall_torque_Nm(const RobotModel& robot, int joint);

/// Largest torque magnitude the joint can apply in the direction `direction` (+1 or -1) at joint
/// speed dq_radps. Driving (direction and speed of the same sign): the line from the stall torque at
/// rest to zero at the no-load speed joint_velocity_limit_radps[joint]; braking or at rest: the
/// stall torque. Both are capped by joint_torque_limit_Nm[joint].
double available_joint_torque_Nm(const RobotModel& robot, int joint, double dq_radps, double direction);

/// Applied torque for a commanded torque at speed dq (the clamp and the torque-speed line);
/// a non-finite command gives 0.
double limit_joint_torque_Nm(const RobotModel& robot, int joint, double tau_cmd_Nm, double dq_radps);

/// limit_joint_torque_Nm for all 12 joints (joint_index order).
Vec12 limit_joint_torques(const RobotModel& robot, const Vec12& tau_cmd_Nm, const Vec12& dq_radps);

}  // namespace cmpc
