#pragma once
// One gait table for robots of every size, by dynamic similarity. config/gaits.yaml's periods
// were tuned on Cheetah 3 (nominal body height h_ref = locomotion.gait_reference_body_height_m,
// 0.45 m). A robot of nominal body height h runs every gait with
//
//   T = T_ref sqrt(h / h_ref)                                  (equal Froude number v^2 / (g h))
//
// the same phase offsets, stance fractions and horizon steps (so the MPC step scales by the same
// factor and the horizon still covers one cycle). It is the rule of legged scaling: a pendulum-like
// stance and swing take time sqrt(l / g); Mini Cheetah's 0.29 m gives 0.80 (trot 0.33 s -> 0.26 s,
// Cheetah-Software's own Mini Cheetah trot is 10 steps of 26 ms), Go2's 0.33 m gives 0.86.
#include "cmpc/control/controller_config.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// sqrt(robot.nominal_body_height_m / config.locomotion.gait_reference_body_height_m).
double gait_time_scale(const RobotModel& robot, const LocomotionParams& locomotion);

/// Scales every gait's period_s of config.gaits by gait_time_scale s (1: unchanged, bit for bit),
/// and its entry speeds by the same rule (lengths scale by h / h_ref = s^2, times by s): the
/// speeds entry_max_vx_mps, entry_max_vy_mps by s, the yaw rate entry_max_yaw_rate_dps by 1 / s.
void scale_gait_timing(const RobotModel& robot, ControllerConfig& config);

}  // namespace cmpc
