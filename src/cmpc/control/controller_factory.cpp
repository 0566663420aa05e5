#include "cmpc/control/controller_factory.hpp"

#include <cmath>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/locomotion_controller.hpp"
#include "cmpc/control/safety.hpp"
#include "cmpc/control/standup.hpp"

namespace cmpc {

std::optional<EstimatorChoice> parse_estimator(std::string_view name) {
  if (name == "kalman") return EstimatorChoice::kKalman;
  if (name == "ground_truth") return EstimatorChoice::kGroundTruth;
  return std::nullopt;
}

std::string_view estimator_name(EstimatorChoice e) {
  return e == EstimatorChoice::kKalman ? "kalman" : "ground_truth";
}

namespace {

double positive_number(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v <= 0.0)
    throw ControllerConfigError(key, "expected a positive number, got '" + text + "'");
  return v;
}

StandupParams standup_params(const std::map<std::string, std::string>& overrides) {
  StandupParams p;
  for (const auto& [key, value] : overrides) {
    if (key.rfind("standup.", 0) != 0) continue;  // the locomotion controller's keys
    if (key == "standup.duration_s") p.duration_s = positive_number(key, value);
    else if (key == "standup.kp_Nm_per_rad") p.kp_Nm_per_rad = positive_number(key, value);
    else if (key == "standup.kd_Nms_per_rad") p.kd_Nms_per_rad = positive_number(key, value);
    else if (key == "standup.weight_feedforward") {
      if (value != "true" && value != "false") throw ControllerConfigError(key, "expected true or false");
      p.weight_feedforward = value == "true";
    } else {
      throw ControllerConfigError(key, "unknown controller setting; known: standup.duration_s, "
                                       "standup.kp_Nm_per_rad, standup.kd_Nms_per_rad, standup.weight_feedforward");
    }
  }
  return p;
}

/// The safety guard's keys (src/cmpc/control/safety.hpp), plus `safety.enabled` (default true)
/// and `safety.mpc_time_budget_us` (default 0: overruns of the MPC update period are only counted).
struct SafetySetup {
  SafetyParams params;
  bool enabled = true;
  double mpc_time_budget_us = 0.0;
};

SafetySetup safety_setup(const std::map<std::string, std::string>& overrides) {
  SafetySetup s;
  auto integer = [](const std::string& key, const std::string& text) {
    const double v = positive_number(key, text);
    if (v != std::floor(v) || v > 1e9) throw ControllerConfigError(key, "expected a positive integer, got '" + text + "'");
    return static_cast<int>(v);
  };
  for (const auto& [key, value] : overrides) {
    if (key.rfind("safety.", 0) != 0) continue;
    SafetyParams& p = s.params;
    if (key == "safety.enabled") {
      if (value != "true" && value != "false") throw ControllerConfigError(key, "expected true or false");
      s.enabled = value == "true";
    } else if (key == "safety.mpc_time_budget_us") s.mpc_time_budget_us = positive_number(key, value);
    else if (key == "safety.fault_persist_ticks") p.fault_persist_ticks = integer(key, value);
    else if (key == "safety.mpc_fault_persist_updates") p.mpc_fault_persist_updates = integer(key, value);
    else if (key == "safety.joint_range_margin_rad") p.joint_range_margin_rad = positive_number(key, value);
    else if (key == "safety.max_joint_speed_radps") p.max_joint_speed_radps = positive_number(key, value);
    else if (key == "safety.max_gyro_radps") p.max_gyro_radps = positive_number(key, value);
    else if (key == "safety.max_accel_mps2") p.max_accel_mps2 = positive_number(key, value);
    else if (key == "safety.damping_Nms_per_rad") p.damping_Nms_per_rad = positive_number(key, value);
    else
      throw ControllerConfigError(key, "unknown safety setting; known: safety.enabled, safety.mpc_time_budget_us, "
                                       "safety.fault_persist_ticks, safety.mpc_fault_persist_updates, "
                                       "safety.joint_range_margin_rad, safety.max_joint_speed_radps, "
                                       "safety.max_gyro_radps, safety.max_accel_mps2, safety.damping_Nms_per_rad");
  }
  return s;
}

/// The `faults.*` keys: injected faults (MpcSupervisor::inject_infeasible_qps).
struct FaultSetup {
  long infeasible_qp_first_update = 0;
  long infeasible_qp_updates = 0;
};

FaultSetup fault_setup(const std::map<std::string, std::string>& overrides) {
  FaultSetup f;
  auto count = [](const std::string& key, const std::string& text) {
    std::size_t used = 0;
    double v = -1.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !(v >= 0.0) || v != std::floor(v) || v > 1e15)
      throw ControllerConfigError(key, "expected an integer >= 0, got '" + text + "'");
    return static_cast<long>(v);
  };
  for (const auto& [key, value] : overrides) {
    if (key.rfind("faults.", 0) != 0) continue;
    if (key == "faults.infeasible_qp_updates") f.infeasible_qp_updates = count(key, value);
    else if (key == "faults.infeasible_qp_first_update") f.infeasible_qp_first_update = count(key, value);
    else
      throw ControllerConfigError(key, "unknown fault-injection setting; known: faults.infeasible_qp_updates, "
                                       "faults.infeasible_qp_first_update");
  }
  return f;
}

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerSetup& setup) {
  if (setup.robot == nullptr) throw std::invalid_argument("make_controller: no robot model");
  auto standup = std::make_unique<StandupController>(*setup.robot, standup_params(setup.overrides));
  // Every other key overrides config/controller.yaml (dotted path, e.g. mpc.alpha).
  std::map<std::string, std::string> locomotion_overrides;
  for (const auto& [key, value] : setup.overrides)
    if (key.rfind("standup.", 0) != 0 && key.rfind("safety.", 0) != 0 && key.rfind("faults.", 0) != 0)
      locomotion_overrides[key] = value;
  const SafetySetup safety = safety_setup(setup.overrides);
  const FaultSetup faults = fault_setup(setup.overrides);
  ControllerConfig config;
  try {
    config = load_controller_config(setup.config_dir, locomotion_overrides);
  } catch (const std::invalid_argument& e) {
    // the override the message names (the loader's messages give the dotted path), else the first
    std::string key = locomotion_overrides.empty() ? std::string("config") : locomotion_overrides.begin()->first;
    const std::string what = e.what();
    for (const auto& [k, v] : locomotion_overrides) {
      if (what.find(k) != std::string::npos) {
        key = k;
        break;
      }
    }
    throw ControllerConfigError(key, what);
  }
  auto locomotion =
      std::make_unique<LocomotionController>(*setup.robot, config, std::move(standup), setup.tick_period_s);
  locomotion->mpc_supervisor().set_time_budget_us(safety.mpc_time_budget_us);
  if (faults.infeasible_qp_updates > 0)
    locomotion->mpc_supervisor().inject_infeasible_qps(faults.infeasible_qp_first_update, faults.infeasible_qp_updates);
  if (!safety.enabled) return locomotion;
  return std::make_unique<SafetyGuard>(*setup.robot, safety.params, std::move(locomotion), setup.tick_period_s);
}

}  // namespace cmpc
