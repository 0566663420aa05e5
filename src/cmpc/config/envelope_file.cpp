#include "cmpc/config/envelope_file.hpp"

#include <vector>

#include "cmpc/config/field_table.hpp"
#include "cmpc/config/reader.hpp"

namespace cmpc {

namespace {

GaitEnvelope read_gait(const YamlMap& m, bool stand) {
  using config::at_least;
  using config::closed;
  GaitEnvelope e;
  e.listed = true;
  if (stand) {
    m.check_keys({"body_height_m", "entry"});
  } else {
    m.check_keys({"vx_mps", "vy_mps", "yaw_rate_dps", "body_height_m", "entry"});
    const config::Pair vx = config::read_pair(m, "vx_mps", closed(-20.0, 20.0), "m/s");
    if (vx[0] > 0.0 || vx[1] < 0.0) m.fail("vx_mps", "expected [backward <= 0, forward >= 0]");
    e.vx_min_mps = vx[0];
    e.vx_max_mps = vx[1];
    e.vy_max_mps = config::read_number(m, "vy_mps", closed(0.0, 20.0), "m/s");
    e.yaw_rate_max_dps = config::read_number(m, "yaw_rate_dps", closed(0.0, 2000.0), "deg/s");
  }
  const config::Pair h = config::read_pair(m, "body_height_m", config::above(0.0), "m");
  e.body_height_min_m = h[0];
  e.body_height_max_m = h[1];
  const YamlMap entry = m.map("entry");
  entry.check_keys({"vx_mps", "vy_mps", "yaw_rate_dps"});
  e.entry_max_vx_mps = config::read_number(entry, "vx_mps", at_least(0.0), "m/s");
  e.entry_max_vy_mps = config::read_number(entry, "vy_mps", at_least(0.0), "m/s");
  e.entry_max_yaw_rate_dps = config::read_number(entry, "yaw_rate_dps", at_least(0.0), "deg/s");
  return e;
}

Envelope load_envelope_checked(const std::string& path, const std::string& robot_name) {
  const YamlMap root(load_yaml_file(path), path, "");
  root.check_keys({"robot", "seeds", "min_held", "measured_at", "gaits"});
  Envelope env;
  env.file = path;
  env.robot = config::read_string(root, "robot");
  if (!robot_name.empty() && env.robot != robot_name)
    root.fail("robot", "expected '" + robot_name + "' (the robot file naming this envelope), got '" + env.robot + "'");
  env.seeds = config::read_int(root, "seeds", config::at_least(1));
  env.min_held = config::read_int(root, "min_held", config::at_least(1));
  if (env.min_held > env.seeds) root.fail("min_held", "expected at most `seeds`");
  if (root.has("measured_at")) (void)config::read_string(root, "measured_at");
  const YamlMap gaits = root.map("gaits");
  std::vector<std::string> names(kGaitNames.begin(), kGaitNames.end());
  gaits.check_keys(names);
  for (int i = 0; i < kNumGaits; ++i)
    if (gaits.has(names[i])) env.gaits[i] = read_gait(gaits.map(names[i]), i == static_cast<int>(GaitId::kStand));
  if (!env.of(GaitId::kStand).listed) gaits.fail("stand", "expected the stand gait (its body height range)");
  return env;
}

}  // namespace

Envelope load_envelope(const std::string& path, const std::string& robot_name) {
  try {
    return load_envelope_checked(path, robot_name);
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, path);  // a reader that missed a check: still bad input, in this file
  }
}

}  // namespace cmpc
