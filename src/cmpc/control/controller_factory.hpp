#pragma once
// The one place that decides which controller a run uses. The scenario runner calls
// make_controller once per run, before the first tick; today it returns the start-up controller
// (src/cmpc/control/standup.hpp), the locomotion controller will replace the body (embedding the
// start-up controller for the first seconds).
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "cmpc/control/io.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// The scenario's `estimator`: the Kalman state estimator, or the simulator's ground truth (then
/// Controller::tick receives a non-null BodyState).
enum class EstimatorChoice { kKalman, kGroundTruth };
std::optional<EstimatorChoice> parse_estimator(std::string_view name);
std::string_view estimator_name(EstimatorChoice e);

/// Everything the runner knows that a controller may need.
struct ControllerSetup {
  const RobotModel* robot = nullptr;  ///< the robot as the controller knows it (no payload); outlives the call only
  std::string config_dir;             ///< the repository's config/ folder (controller.yaml, gaits.yaml)
  /// The scenario's controller_overrides flattened to dotted keys ("swing.kp" -> "700"), values as
  /// written in the YAML (scalars as text, lists as "[a, b, c]").
  std::map<std::string, std::string> overrides;
  EstimatorChoice estimator = EstimatorChoice::kKalman;
  double tick_period_s = 0.001;       ///< Controller::tick is called at this period
  bool starts_lying = true;           ///< the run starts with the robot lying on the ground
};

/// A bad controller_overrides entry: key() is the dotted key ("standup.kp_Nm_per_rad").
class ControllerConfigError : public std::runtime_error {
 public:
  ControllerConfigError(std::string key, const std::string& what) : std::runtime_error(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Builds the controller for one run. Throws ControllerConfigError for an unknown or malformed
/// override (the runner reports it as bad input, exit 2). Keys understood today:
/// standup.duration_s, standup.kp_Nm_per_rad, standup.kd_Nms_per_rad, standup.weight_feedforward,
/// safety.* (the safety guard that wraps the controller, src/cmpc/control/safety.hpp), and any
/// dotted key of config/controller.yaml (e.g. mpc.alpha, leg_control.swing_natural_frequency_hz).
/// Fault injection (tests, demonstrations): faults.infeasible_qp_updates (how many MPC updates
/// get an infeasible QP) and faults.infeasible_qp_first_update (from which update on, 0-based;
/// default 0), see MpcSupervisor::inject_infeasible_qps. The controllers run at
/// setup.tick_period_s (a positive number; std::invalid_argument otherwise).
std::unique_ptr<Controller> make_controller(const ControllerSetup& setup);

}  // namespace cmpc
