#include "cmpc/config/scenario_file.hpp"

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "cmpc/config/reader.hpp"

namespace cmpc::scenario {

namespace fs = std::filesystem;

std::string repo_root() {
  if (const char* env = std::getenv("CMPC_ROOT"); env != nullptr && *env != '\0') return env;
  return CMPC_SOURCE_DIR;
}

namespace {

std::string index_path(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

Range read_range(const YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.numbers(key, 2);
  if (v[0] > v[1]) m.fail(key, "expected [min, max] with min <= max");
  return {v[0], v[1]};
}

std::optional<Range> optional_range(const YamlMap& m, const std::string& key) {
  if (!m.has(key)) return std::nullopt;
  return read_range(m, key);
}

std::optional<double> optional_number(const YamlMap& m, const std::string& key) {
  if (!m.has(key)) return std::nullopt;
  return m.number(key);
}

std::optional<double> optional_positive(const YamlMap& m, const std::string& key) {
  if (!m.has(key)) return std::nullopt;
  return m.number_at_least(key, 0.0, true);
}

/// A YAML list (or nothing) at key; returns its entries.
std::vector<YAML::Node> read_list(const YamlMap& m, const std::string& key) {
  std::vector<YAML::Node> out;
  if (!m.has(key)) return out;
  const YAML::Node list = m.child(key);
  if (!list.IsSequence()) m.fail(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list[i]);
  return out;
}

std::array<double, 4> read_region(const YamlMap& m) {
  const std::vector<double> r = m.numbers("region_m", 4);
  if (!(r[0] < r[1]) || !(r[2] < r[3])) m.fail("region_m", "expected [x0, x1, y0, y1] with x0 < x1 and y0 < y1");
  return {r[0], r[1], r[2], r[3]};
}

sim::TerrainFeature read_feature(const YamlMap& m, std::uint64_t default_seed) {
  sim::TerrainFeature f;
  const std::string type = m.string("type");
  f.seed = default_seed;
  if (type == "slope") {
    m.check_keys({"type", "angle_deg", "start_x_m", "length_m", "width_m"});
    f.type = sim::TerrainFeatureType::kSlope;
    f.angle_deg = m.number("angle_deg");
    if (std::abs(f.angle_deg) >= 60.0) m.fail("angle_deg", "expected an angle between -60 and 60 degrees");
    f.start_x_m = m.number("start_x_m");
    f.length_m = m.number_at_least("length_m", 0.0, true);
  } else if (type == "stairs") {
    m.check_keys({"type", "steps", "rise_m", "run_m", "start_x_m", "width_m", "descend", "landing_m"});
    f.type = sim::TerrainFeatureType::kStairs;
    f.steps = m.integer("steps", 0);
    if (f.steps < 1) m.fail("steps", "expected an integer >= 1");
    f.rise_m = m.number_at_least("rise_m", 0.0, true);
    f.run_m = m.number_at_least("run_m", 0.0, true);
    f.start_x_m = m.number("start_x_m");
    f.descend = m.boolean("descend", false);
    f.landing_m = m.number_at_least("landing_m", 0.0, true, 1.0);
  } else if (type == "debris") {
    m.check_keys({"type", "count", "size_m", "region_m", "seed", "loose"});
    f.type = sim::TerrainFeatureType::kDebris;
    f.count = m.integer("count", 0);
    if (f.count < 0 || f.count > 2000) m.fail("count", "expected an integer in [0, 2000]");
    const std::vector<double> size = m.numbers("size_m", 2);
    if (!(size[0] > 0.0) || size[0] > size[1]) m.fail("size_m", "expected [min, max] with 0 < min <= max");
    f.size_m = {size[0], size[1]};
    f.region_m = read_region(m);
    f.seed = static_cast<std::uint64_t>(m.integer("seed", static_cast<int>(default_seed)));
    f.loose = m.boolean("loose", false);
  } else if (type == "rough") {
    m.check_keys({"type", "amplitude_m", "region_m", "seed", "cell_m", "feature_m"});
    f.type = sim::TerrainFeatureType::kRough;
    f.amplitude_m = m.number_at_least("amplitude_m", 0.0, true);
    f.region_m = read_region(m);
    f.seed = static_cast<std::uint64_t>(m.integer("seed", static_cast<int>(default_seed)));
    f.cell_m = m.number_at_least("cell_m", 0.005, false, f.cell_m);
    f.feature_m = m.number_at_least("feature_m", 0.01, false, f.feature_m);
    const double cells = (f.region_m[1] - f.region_m[0]) * (f.region_m[3] - f.region_m[2]) / (f.cell_m * f.cell_m);
    if (cells > 4e6) m.fail("region_m", "expected a region of at most 4 million heightfield cells (raise cell_m)");
  } else {
    m.fail("type", "unknown terrain type '" + type + "'; expected one of: slope, stairs, debris, rough");
  }
  if (m.has("width_m")) f.width_m = m.number_at_least("width_m", 0.0, true);
  return f;
}

sim::TerrainSpec read_terrain(const YamlMap& t, std::uint64_t seed) {
  t.check_keys({"friction", "features"});
  sim::TerrainSpec spec;
  spec.friction = t.number_at_least("friction", 0.0, true, spec.friction);
  const std::vector<YAML::Node> features = read_list(t, "features");
  for (std::size_t i = 0; i < features.size(); ++i)
    spec.features.push_back(
        read_feature(YamlMap(features[i], t.file(), index_path(t.field("features"), i)), seed * 1000 + i + 1));
  return spec;
}

CommandEntry read_command(const YamlMap& m) {
  m.check_keys({"t_s", "gait", "vx_mps", "vy_mps", "yaw_rate_dps", "body_height_m", "swing_height_m",
                "stance_width_m", "ramp_s"});
  CommandEntry c;
  c.t_s = m.number_at_least("t_s", 0.0, false);
  if (m.has("gait")) {
    const std::string name = m.string("gait");
    c.gait = parse_gait(name);
    if (!c.gait) {
      std::string list;
      for (auto n : kGaitNames) {
        if (!list.empty()) list += ", ";
        list += n;
      }
      m.fail("gait", "unknown gait '" + name + "'; expected one of: " + list);
    }
  }
  c.vx_mps = optional_number(m, "vx_mps");
  c.vy_mps = optional_number(m, "vy_mps");
  c.yaw_rate_dps = optional_number(m, "yaw_rate_dps");
  c.body_height_m = optional_positive(m, "body_height_m");
  if (m.has("swing_height_m")) c.swing_height_m = m.number_at_least("swing_height_m", 0.0, false);
  if (m.has("stance_width_m")) c.stance_width_m = m.number_at_least("stance_width_m", 0.0, false);
  c.ramp_s = m.number_at_least("ramp_s", 0.0, false, 0.0);
  return c;
}

Disturbance read_disturbance(const YamlMap& m) {
  m.check_keys({"t_s", "type", "force_N", "duration_s", "point_body_m", "frame"});
  const std::string type = m.string("type");
  if (type != "push") m.fail("type", "unknown disturbance type '" + type + "'; expected: push");
  Disturbance d;
  d.t_s = m.number_at_least("t_s", 0.0, false);
  d.force_N = m.vec3("force_N");
  d.duration_s = m.number_at_least("duration_s", 0.0, true);
  d.point_body_m = m.vec3("point_body_m", Vec3::Zero());
  const std::string frame = m.string("frame", "world");
  if (frame != "world" && frame != "body") m.fail("frame", "expected world or body");
  d.force_in_body_frame = frame == "body";
  return d;
}

WindowExpect read_window(const YamlMap& m) {
  m.check_keys({"from_s", "to_s", "vx_mps", "vy_mps", "yaw_rate_dps", "z_m", "height_m", "roll_deg", "pitch_deg",
                "max_abs_roll_deg", "max_abs_pitch_deg"});
  WindowExpect w;
  w.from_s = m.number_at_least("from_s", 0.0, false);
  w.to_s = m.number("to_s");
  if (!(w.to_s > w.from_s)) m.fail("to_s", "expected to_s > from_s");
  w.vx_mps = optional_range(m, "vx_mps");
  w.vy_mps = optional_range(m, "vy_mps");
  w.yaw_rate_dps = optional_range(m, "yaw_rate_dps");
  w.z_m = optional_range(m, "z_m");
  w.height_m = optional_range(m, "height_m");
  w.roll_deg = optional_range(m, "roll_deg");
  w.pitch_deg = optional_range(m, "pitch_deg");
  w.max_abs_roll_deg = optional_positive(m, "max_abs_roll_deg");
  w.max_abs_pitch_deg = optional_positive(m, "max_abs_pitch_deg");
  return w;
}

Expectations read_expect(const YamlMap& m) {
  m.check_keys({"no_fall", "max_abs_roll_deg", "max_abs_pitch_deg", "windows", "min_x_m", "max_x_m", "min_y_m",
                "max_y_m", "min_z_m", "max_z_m", "final_yaw_deg", "max_mpc_failures"});
  Expectations e;
  if (m.has("no_fall")) e.no_fall = m.boolean("no_fall", true);
  e.max_abs_roll_deg = optional_positive(m, "max_abs_roll_deg");
  e.max_abs_pitch_deg = optional_positive(m, "max_abs_pitch_deg");
  const std::vector<YAML::Node> windows = read_list(m, "windows");
  for (std::size_t i = 0; i < windows.size(); ++i)
    e.windows.push_back(read_window(YamlMap(windows[i], m.file(), index_path(m.field("windows"), i))));
  e.min_x_m = optional_number(m, "min_x_m");
  e.max_x_m = optional_number(m, "max_x_m");
  e.min_y_m = optional_number(m, "min_y_m");
  e.max_y_m = optional_number(m, "max_y_m");
  e.min_z_m = optional_number(m, "min_z_m");
  e.max_z_m = optional_number(m, "max_z_m");
  e.final_yaw_deg = optional_range(m, "final_yaw_deg");
  if (m.has("max_mpc_failures")) {
    e.max_mpc_failures = m.integer("max_mpc_failures", 0);
    if (*e.max_mpc_failures < 0) m.fail("max_mpc_failures", "expected an integer >= 0");
  }
  return e;
}

RobotOverrides read_robot_overrides(const YamlMap& m) {
  m.check_keys({"payload_kg", "payload_offset_body_m", "joint_velocity_limit_rad_s", "torque_limit_Nm",
                "sensor_noise_scale"});
  RobotOverrides r;
  r.payload_kg = m.number_at_least("payload_kg", 0.0, false, 0.0);
  r.payload_offset_body_m = m.vec3("payload_offset_body_m", Vec3::Zero());
  if (m.has("joint_velocity_limit_rad_s")) r.joint_velocity_limit_radps = m.number_at_least("joint_velocity_limit_rad_s", 0.0, true);
  if (m.has("torque_limit_Nm")) r.torque_limit_Nm = m.number_at_least("torque_limit_Nm", 0.0, true);
  r.sensor_noise_scale = m.number_at_least("sensor_noise_scale", 0.0, false, 1.0);
  return r;
}

/// controller_overrides -> dotted keys; values are scalars' text or "[a, b, ...]" for lists.
void flatten(const YAML::Node& n, const std::string& prefix, const std::string& file,
             std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n)
      flatten(kv.second,
              prefix + "." + yaml_key(kv.first, file, "controller_overrides" + prefix, "a setting name, e.g. mpc.alpha"),
              file, out);
  } else if (n.IsSequence()) {
    std::string s = "[";
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) throw YamlError(file, prefix, "expected a list of scalars", yaml_line(n));
      if (i) s += ", ";
      s += n[i].Scalar();
    }
    if (!out.emplace(prefix.substr(1), s + "]").second)
      throw YamlError(file, "controller_overrides" + prefix, "duplicate key", yaml_line(n));
  } else if (n.IsScalar()) {
    if (!out.emplace(prefix.substr(1), n.Scalar()).second)
      throw YamlError(file, "controller_overrides" + prefix, "duplicate key", yaml_line(n));
  } else {
    throw YamlError(file, "controller_overrides" + prefix, "expected a value", yaml_line(n));
  }
}

std::string resolve_robot(const YamlMap& root, const std::string& robot) {
  std::string path;
  if (robot.size() > 5 && robot.substr(robot.size() - 5) == ".yaml")
    path = (fs::path(root.file()).parent_path() / robot).string();
  else
    path = repo_root() + "/robots/" + robot + ".yaml";
  std::error_code ec;  // non-throwing: a name too long for the file system is no robot file either
  if (!fs::is_regular_file(path, ec)) root.fail("robot", "no robot file " + path + " (expected robots/<name>.yaml)");
  return path;
}

/// Applies one --set KEY=VALUE to the YAML tree.
void apply_assignment(YAML::Node root, const std::string& file, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw YamlError(file, "", "--set '" + assignment + "': expected KEY=VALUE (e.g. duration_s=3)");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw YamlError(file, key, "--set: malformed value: " + e.msg);
  }
  static const std::regex token(R"(([A-Za-z_][A-Za-z0-9_]*)((\[[0-9]+\])*))");
  YAML::Node cur = root;
  std::string done;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    std::smatch match;
    if (!std::regex_match(part, match, token)) throw YamlError(file, key, "--set: malformed key");
    const bool last_part = dot == std::string::npos;
    std::vector<std::size_t> indices;
    static const std::regex idx(R"(\[([0-9]+)\])");
    const std::string idx_text = match[2];
    for (auto it = std::sregex_iterator(idx_text.begin(), idx_text.end(), idx); it != std::sregex_iterator(); ++it)
      indices.push_back(std::stoul((*it)[1]));
    if (!done.empty()) done += '.';
    done += match[1].str();
    if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap()) throw YamlError(file, key, "--set: " + done + " is not a mapping");
    if (last_part && indices.empty()) {
      cur[std::string(match[1])] = value;
      return;
    }
    YAML::Node next = cur[std::string(match[1])];
    for (std::size_t k = 0; k < indices.size(); ++k) {
      if (!next.IsSequence() || indices[k] >= next.size())
        throw YamlError(file, key, "--set: " + done + " has no entry [" + std::to_string(indices[k]) + "]");
      done += '[';
      done += std::to_string(indices[k]);
      done += ']';
      if (last_part && k + 1 == indices.size()) {
        next[indices[k]] = value;
        return;
      }
      YAML::Node child = next[indices[k]];
      next.reset(child);
    }
    cur.reset(next);
    start = dot + 1;
  }
}

void read_top_level(const YamlMap& root, Scenario& s) {
  root.check_keys({"name", "description", "robot", "duration_s", "seed", "estimator", "robot_overrides",
                   "controller_overrides", "terrain", "initial", "commands", "disturbances", "expect"});
  s.name = root.string("name");
  static const std::regex name_ok("[A-Za-z0-9_.-]+");
  if (!std::regex_match(s.name, name_ok) || s.name == "." || s.name == "..")
    root.fail("name", "expected a folder-safe name (letters, digits, '_', '-', '.')");
  s.description = root.string("description", "");
  s.robot = root.string("robot", "cheetah3");
  s.robot_path = resolve_robot(root, s.robot);
  s.duration_s = root.number_at_least("duration_s", 0.0, true);
  if (s.duration_s > 3600.0) root.fail("duration_s", "expected at most 3600 s");
  const int seed = root.integer("seed", 1);
  if (seed < 0) root.fail("seed", "expected an integer >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  const std::string estimator = root.string("estimator", "kalman");
  const auto est = parse_estimator(estimator);
  if (!est) root.fail("estimator", "unknown estimator '" + estimator + "'; expected kalman or ground_truth");
  s.estimator = *est;
  const std::string initial = root.string("initial", "lying");
  if (initial != "lying" && initial != "standing") root.fail("initial", "expected lying or standing");
  s.initial_lying = initial == "lying";
}

Scenario load_scenario_checked(const std::string& path, const std::vector<std::string>& assignments) {
  YAML::Node doc = load_yaml_file(path);
  if (!doc.IsMap()) throw YamlError(path, "", "expected a mapping of scenario fields at the top level");
  for (const std::string& a : assignments) apply_assignment(doc, path, a);
  const YamlMap root(doc, path, "");
  Scenario s;
  s.file = path;
  read_top_level(root, s);
  if (root.has("robot_overrides")) s.robot_overrides = read_robot_overrides(root.map("robot_overrides"));
  if (root.has("controller_overrides")) {
    const YamlMap co = root.map("controller_overrides");
    flatten(co.node(), "", path, s.controller_overrides);
  }
  if (root.has("terrain")) s.terrain = read_terrain(root.map("terrain"), s.seed);
  const std::vector<YAML::Node> commands = read_list(root, "commands");
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const YamlMap m(commands[i], path, index_path("commands", i));
    s.commands.push_back(read_command(m));
    if (i > 0 && s.commands[i].t_s < s.commands[i - 1].t_s)
      m.fail("t_s", "expected commands in time order (t_s >= the previous entry's)");
  }
  const std::vector<YAML::Node> disturbances = read_list(root, "disturbances");
  for (std::size_t i = 0; i < disturbances.size(); ++i)
    s.disturbances.push_back(read_disturbance(YamlMap(disturbances[i], path, index_path("disturbances", i))));
  if (root.has("expect")) s.expect = read_expect(root.map("expect"));
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& assignments) {
  try {
    return load_scenario_checked(path, assignments);
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, path);  // a reader that missed a check: still bad input, in this file
  }
}

}  // namespace cmpc::scenario
