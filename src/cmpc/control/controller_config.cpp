#include "cmpc/control/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "cmpc/robot/yaml_fields.hpp"

namespace cmpc {

namespace {

YAML::Node load_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

// Applies "a.b.c" = value onto root, refusing keys that the file does not already have.
void apply_override(YAML::Node root, const std::string& dotted, const std::string& value, const std::string& source) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    parts.push_back(dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsDefined() || child.IsNull())
      throw std::invalid_argument(source + ": controller override `" + dotted + "`: unknown key `" + parts[i] + "`");
    chain.push_back(child);
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(source + ": controller override `" + dotted + "`: cannot parse value `" + value + "`");
  }
  chain[chain.size() - 2][parts.back()] = parsed;
}

double number(const YAML::Node& map, const std::string& key, const std::string& where, double lo, double hi) {
  const YAML::Node n = map[key];
  if (!n) throw std::invalid_argument(where + "." + key + ": missing");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + "." + key + ": expected a number");
  }
  if (!std::isfinite(v) || v < lo || v > hi)
    throw std::invalid_argument(where + "." + key + ": expected a value in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(v));
  return v;
}

void only_keys(const YAML::Node& map, const std::set<std::string>& keys, const std::string& where) {
  if (!map || !map.IsMap()) throw std::invalid_argument(where + ": expected a map");
  for (const auto& kv : map) {
    const std::string key = yaml_key_or_invalid(kv.first, where, "a setting name");
    if (!keys.count(key)) throw std::invalid_argument(where + "." + key + ": unknown key");
  }
}

ControllerConfig load_checked(const std::string& config_dir, const std::map<std::string, std::string>& overrides) {
  const std::string path = config_dir + "/controller.yaml";
  YAML::Node root = load_file(path);
  for (const auto& [key, value] : overrides) apply_override(root, key, value, path);
  only_keys(root, {"mpc", "leg_control", "footholds", "contact", "locomotion", "estimator"}, path + ": ");
  ControllerConfig c;
  c.mpc = mpc_params_from_yaml(root["mpc"], path);

  const std::string leg = path + ": leg_control";
  const YAML::Node l = root["leg_control"];
  only_keys(l, {"swing_natural_frequency_hz", "swing_damping_ratio", "stance_damping_Ns_per_m",
                "default_swing_height_m", "late_contact_reach_speed_mps", "max_late_reach_m", "touchdown_depth_m",
                "swing_apex_phase", "swing_xy_start_phase", "swing_xy_end_phase", "swing_shape_max_xy_speed_mps",
                "swing_shape_full_height_m"}, leg);
  c.leg.swing_natural_frequency_hz = number(l, "swing_natural_frequency_hz", leg, 0.1, 100);
  c.leg.swing_damping_ratio = number(l, "swing_damping_ratio", leg, 0.0, 5);
  c.leg.stance_damping_Ns_per_m = number(l, "stance_damping_Ns_per_m", leg, 0.0, 1e4);
  c.leg.default_swing_height_m = number(l, "default_swing_height_m", leg, 0.0, 0.4);
  c.leg.late_contact_reach_speed_mps = number(l, "late_contact_reach_speed_mps", leg, 0.0, 5);
  c.leg.touchdown_depth_m = number(l, "touchdown_depth_m", leg, 0.0, 0.1);
  c.leg.max_late_reach_m = number(l, "max_late_reach_m", leg, 0.0, 0.5);
  c.leg.swing_apex_phase = number(l, "swing_apex_phase", leg, 0.1, 0.9);
  c.leg.swing_xy_start_phase = number(l, "swing_xy_start_phase", leg, 0.0, 0.5);
  c.leg.swing_xy_end_phase = number(l, "swing_xy_end_phase", leg, 0.5, 1.0);
  c.leg.swing_shape_max_xy_speed_mps = number(l, "swing_shape_max_xy_speed_mps", leg, 0.1, 100.0);
  c.leg.swing_shape_full_height_m = number(l, "swing_shape_full_height_m", leg, 0.0, 0.5);
  if (c.leg.swing_shape_full_height_m <= c.leg.default_swing_height_m)
    throw std::invalid_argument(leg + ".swing_shape_full_height_m: must be above default_swing_height_m");
  if (c.leg.swing_xy_end_phase - c.leg.swing_xy_start_phase < 0.2)
    throw std::invalid_argument(leg + ".swing_xy_end_phase: must be at least 0.2 after swing_xy_start_phase");

  const std::string fh = path + ": footholds";
  const YAML::Node f = root["footholds"];
  only_keys(f, {"velocity_feedback_gain_s", "centripetal_gain", "max_step_from_hip_m", "max_rise_above_feet_m"}, fh);
  c.footholds.velocity_feedback_gain_s = number(f, "velocity_feedback_gain_s", fh, 0.0, 1.0);
  c.footholds.centripetal_gain = number(f, "centripetal_gain", fh, 0.0, 5.0);
  c.footholds.max_step_from_hip_m = number(f, "max_step_from_hip_m", fh, 0.01, 1.0);
  c.footholds.max_rise_above_feet_m = number(f, "max_rise_above_feet_m", fh, 0.0, 1.0);

  const std::string ct = path + ": contact";
  const YAML::Node k = root["contact"];
  only_keys(k, {"observer_gain_per_s", "force_threshold_N", "min_swing_phase", "lost_contact_force_ratio",
                "lost_contact_min_force_N", "lost_contact_time_s"}, ct);
  c.contact.observer_gain_per_s = number(k, "observer_gain_per_s", ct, 1.0, 1000.0);
  c.contact.force_threshold_N = number(k, "force_threshold_N", ct, 1.0, 1000.0);
  c.contact.min_swing_phase = number(k, "min_swing_phase", ct, 0.0, 1.0);
  c.contact.lost_contact_force_ratio = number(k, "lost_contact_force_ratio", ct, 0.0, 1.0);
  c.contact.lost_contact_min_force_N = number(k, "lost_contact_min_force_N", ct, 0.0, 1000.0);
  c.contact.lost_contact_time_s = number(k, "lost_contact_time_s", ct, 0.001, 0.1);

  const std::string lo = path + ": locomotion";
  const YAML::Node m = root["locomotion"];
  only_keys(m, {"mpc_update_period_s", "max_accel_mps2", "max_yaw_accel_radps2", "max_position_error_m", "min_replan_interval_s", "pitch_follows_slope", "footholds_follow_slope", "max_pitch_reference_deg", "lower_on_descent"}, lo);
  c.locomotion.mpc_update_period_s = number(m, "mpc_update_period_s", lo, 0.005, 0.05);
  c.locomotion.max_accel_mps2 = number(m, "max_accel_mps2", lo, 0.1, 100.0);
  c.locomotion.max_yaw_accel_radps2 = number(m, "max_yaw_accel_radps2", lo, 0.1, 1000.0);
  c.locomotion.max_position_error_m = number(m, "max_position_error_m", lo, 0.0, 1.0);
  c.locomotion.min_replan_interval_s = number(m, "min_replan_interval_s", lo, 0.001, 0.05);
  c.locomotion.pitch_follows_slope = number(m, "pitch_follows_slope", lo, 0.0, 1.0);
  c.locomotion.footholds_follow_slope = number(m, "footholds_follow_slope", lo, 0.0, 1.0);
  c.locomotion.max_pitch_reference_deg = number(m, "max_pitch_reference_deg", lo, 0.0, 45.0);
  c.locomotion.lower_on_descent = number(m, "lower_on_descent", lo, 0.0, 2.0);

  c.estimator = estimator_params_from_yaml(root["estimator"], path);

  const std::string gait_path = config_dir + "/gaits.yaml";
  c.gaits = gait_table_from_yaml(load_file(gait_path), gait_path);
  return c;
}

}  // namespace

ControllerConfig load_controller_config(const std::string& config_dir,
                                        const std::map<std::string, std::string>& overrides) {
  try {
    return load_checked(config_dir, overrides);
  } catch (const YAML::Exception& e) {  // a reader that missed a check: still bad input
    throw std::invalid_argument(config_dir + "/controller.yaml (with its overrides): unexpected YAML content (yaml-cpp: " +
                                e.msg + ")");
  }
}

}  // namespace cmpc
