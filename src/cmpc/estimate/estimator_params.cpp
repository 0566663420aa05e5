#include "cmpc/estimate/estimator_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "cmpc/robot/yaml_fields.hpp"

namespace cmpc {

EstimatorParams default_estimator_params() { return EstimatorParams{}; }

namespace {

void read_section(const YAML::Node& node, const std::string& where, const std::map<std::string, double*>& fields) {
  if (!node) return;
  if (!node.IsMap()) throw std::invalid_argument(where + ": expected a map");
  for (const auto& kv : node) {
    const std::string key = yaml_key_or_invalid(kv.first, where, "a parameter name");
    const auto it = fields.find(key);
    if (it == fields.end()) throw std::invalid_argument(where + "." + key + ": unknown key");
    double v = 0.0;
    try {
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where + "." + key + ": expected a number");
    }
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(where + "." + key + ": expected a positive number, got " + std::to_string(v));
    *it->second = v;
  }
}

}  // namespace

EstimatorParams estimator_params_from_yaml(const YAML::Node& node, const std::string& source) {
  EstimatorParams p = default_estimator_params();
  if (!node || node.IsNull()) return p;
  const std::string at = source + ": estimator";
  if (!node.IsMap()) throw std::invalid_argument(at + ": expected a map");
  for (const auto& kv : node) {
    const std::string key = yaml_key_or_invalid(kv.first, at, "orientation or kalman");
    if (key != "orientation" && key != "kalman") throw std::invalid_argument(at + "." + key + ": unknown key");
  }
  OrientationFilterParams& o = p.orientation;
  read_section(node["orientation"], at + ".orientation",
               {{"correction_gain_per_s", &o.correction_gain_per_s},
                {"bias_gain_per_s2", &o.bias_gain_per_s2},
                {"max_gyro_bias_radps", &o.max_gyro_bias_radps}});
  KalmanFilterParams& k = p.kalman;
  read_section(node["kalman"], at + ".kalman",
               {{"accel_noise_mps2_per_sqrt_hz", &k.accel_noise_mps2_per_sqrt_hz},
                {"position_noise_m_per_sqrt_hz", &k.position_noise_m_per_sqrt_hz},
                {"foot_noise_m_per_sqrt_hz", &k.foot_noise_m_per_sqrt_hz},
                {"untrusted_foot_noise_m_per_sqrt_hz", &k.untrusted_foot_noise_m_per_sqrt_hz},
                {"kinematic_position_noise_m", &k.kinematic_position_noise_m},
                {"kinematic_velocity_noise_mps", &k.kinematic_velocity_noise_mps},
                {"untrusted_variance_scale", &k.untrusted_variance_scale},
                {"touchdown_ramp_s", &k.touchdown_ramp_s},
                {"vertical_settle_s", &k.vertical_settle_s},
                {"liftoff_ramp_s", &k.liftoff_ramp_s},
                {"foothold_height_noise_m", &k.foothold_height_noise_m},
                {"foothold_step_gate_m", &k.foothold_step_gate_m},
                {"foothold_plane_tolerance_m", &k.foothold_plane_tolerance_m},
                {"slip_velocity_mps", &k.slip_velocity_mps},
                {"initial_position_sigma_m", &k.initial_position_sigma_m},
                {"initial_velocity_sigma_mps", &k.initial_velocity_sigma_mps},
                {"dropped_input_accel_sigma_mps2", &k.dropped_input_accel_sigma_mps2}});
  return p;
}

}  // namespace cmpc
