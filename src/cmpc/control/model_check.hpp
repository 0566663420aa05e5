#pragma once
// Consistency of the controller's own model with the robot it drives, checked once when a run is
// built (never in the tick). The MPC plans with a single rigid body (mpc.body in
// config/controller.yaml, mpc.mass_kg and mpc.inertia_body_kgm2) that is set apart from the robot file on purpose (Cheetah 3 keeps the
// paper's Table I values): a body far from the robot's own mass is almost always a wrong file or
// a unit slip (grams for kilograms), and is reported as a warning, not an error, so deliberate
// model-mismatch experiments still run.
#include <string>
#include <vector>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// The documented margin: a warning when |m_mpc - m_robot| > kMpcMassWarnFraction * m_robot,
/// m_robot the multibody model's total (RobotModel::total_mass_kg: trunk, links and rotors; no
/// scenario payload). Cheetah 3: Table I's 43 kg against the robot file's 47.4 kg, 9%.
inline constexpr double kMpcMassWarnFraction = 0.15;

/// Human-readable warnings (empty when the model is consistent with the robot).
std::vector<std::string> model_mismatch_warnings(const RobotModel& robot, const ControllerConfig& config);

}  // namespace cmpc
