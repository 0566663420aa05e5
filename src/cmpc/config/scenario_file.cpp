#include "cmpc/config/scenario_file.hpp"

#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <regex>

#include "cmpc/config/field_table.hpp"
#include "cmpc/config/reader.hpp"

namespace cmpc::scenario {

namespace fs = std::filesystem;

std::string repo_root() {
  if (const char* env = std::getenv("CMPC_ROOT"); env != nullptr && *env != '\0') return env;
  return CMPC_SOURCE_DIR;
}

namespace {

std::string index_path(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

using config::above;
using config::at_least;
using config::Choice;
using config::closed;
using config::FieldTable;
using config::kOptional;

/// The sections of a scenario file, one table each (key, member, unit, range, doc). What the
/// tables cannot say stays as short code after the read: the name's characters, to_s > from_s,
/// x0 < x1 in a region, a feature's type choosing its table, commands in time order.

std::vector<const char*> gait_names() {
  std::vector<const char*> names;
  for (std::string_view n : kGaitNames) names.push_back(n.data());  // string literals: terminated
  return names;
}

constexpr const char* kEstimatorNames[] = {"kalman", "ground_truth"};
const config::Range kSeedRange = closed(0, 2e9);

const FieldTable<Scenario>& top_level_fields() {
  using S = Scenario;
  static const FieldTable<S> t = {
      {"name", &S::name, "", {}, "the run's folder name: letters, digits, '_', '-', '.'"},
      {"description", &S::description, "", {}, "free text", kOptional},
      {"robot", &S::robot, "", {}, "robots/<robot>.yaml, or a path ending in .yaml (relative to the file); default cheetah3",
       kOptional},
      {"duration_s", &S::duration_s, "s", config::Range{0.0, 3600.0, true, false}, "simulated time"},
      {"seed", &S::seed, "", kSeedRange, "random seed (sensor noise, terrain); default 1", kOptional},
      {"estimator",
       Choice<S>{std::vector<const char*>(std::begin(kEstimatorNames), std::end(kEstimatorNames)),
                 [](S& s, std::size_t i) { s.estimator = *parse_estimator(kEstimatorNames[i]); }, "estimator"},
       "", {}, "state estimator; default kalman", kOptional},
      {"initial", Choice<S>{{"lying", "standing"}, [](S& s, std::size_t i) { s.initial_lying = i == 0; }, "initial pose"},
       "", {}, "start pose; default lying", kOptional},
  };
  return t;
}
/// The top-level keys that are sections (read by their own tables), in the file's order.
const std::vector<std::string> kSections = {"robot_overrides", "controller_overrides", "terrain", "commands",
                                            "disturbances", "expect"};

const FieldTable<RobotOverrides>& robot_override_fields() {
  using S = RobotOverrides;
  static const FieldTable<S> t = {
      {"payload_kg", &S::payload_kg, "kg", closed(0, 500), "extra mass on the trunk", kOptional},
      {"payload_offset_body_m", &S::payload_offset_body_m, "m", {}, "payload position, body frame", kOptional},
      {"joint_velocity_limit_radps", &S::joint_velocity_limit_radps, "rad/s", config::left_open(0, 500),
       "joint speed limit instead of the robot file's"},
      {"joint_torque_limit_Nm", &S::joint_torque_limit_Nm, "N m", config::left_open(0, 5000), "joint torque limit instead of the robot file's"},
      {"sensor_noise_scale", &S::sensor_noise_scale, "", closed(0, 100), "sensor noise multiplier (0: perfect sensors)",
       kOptional},
  };
  return t;
}

const FieldTable<sim::TerrainSpec>& terrain_fields() {
  static const FieldTable<sim::TerrainSpec> t = {
      {"friction", &sim::TerrainSpec::friction, "", above(0), "ground friction coefficient", kOptional},
  };
  return t;
}

using F = sim::TerrainFeature;
constexpr const char* kFeatureNames[] = {"slope", "stairs", "debris", "rough"};
constexpr sim::TerrainFeatureType kFeatureTypes[] = {sim::TerrainFeatureType::kSlope, sim::TerrainFeatureType::kStairs,
                                                     sim::TerrainFeatureType::kDebris, sim::TerrainFeatureType::kRough};

const FieldTable<F>& feature_type_field() {
  static const FieldTable<F> t = {
      {"type",
       Choice<F>{std::vector<const char*>(std::begin(kFeatureNames), std::end(kFeatureNames)),
                 [](F& f, std::size_t i) { f.type = kFeatureTypes[i]; }, "terrain type"},
       "", {}, "the feature's kind: decides its other keys"},
  };
  return t;
}

/// The keys of each feature type, in kFeatureNames order.
const std::array<FieldTable<F>, 4>& feature_fields() {
  static const std::array<FieldTable<F>, 4> t = {
      FieldTable<F>{
          {"angle_deg", &F::angle_deg, "deg", config::Range{-60.0, 60.0, true, true}, "incline (positive: uphill in +x)"},
          {"start_x_m", &F::start_x_m, "m", {}, "where the incline starts"},
          {"length_m", &F::length_m, "m", above(0), "length along x"},
          {"width_m", &F::width_m, "m", above(0), "width along y", kOptional},
      },
      FieldTable<F>{
          {"steps", &F::steps, "", at_least(1), "number of steps"},
          {"rise_m", &F::rise_m, "m", above(0), "step height"},
          {"run_m", &F::run_m, "m", above(0), "step depth"},
          {"start_x_m", &F::start_x_m, "m", {}, "where the first step starts"},
          {"width_m", &F::width_m, "m", above(0), "width along y", kOptional},
          {"descend", &F::descend, "", {}, "stairs down instead of up", kOptional},
          {"landing_m", &F::landing_m, "m", above(0), "landing length at the top", kOptional},
      },
      FieldTable<F>{
          {"count", &F::count, "", closed(0, 2000), "number of boxes", kOptional},
          {"size_m", &F::size_m, "m", above(0), "box edge length [min, max]"},
          {"region_m", &F::region_m, "m", {}, "[x0, x1, y0, y1], x0 < x1, y0 < y1"},
          {"seed", &F::seed, "", kSeedRange, "placement seed; default from the scenario's seed", kOptional},
          {"loose", &F::loose, "", {}, "free boxes instead of fixed ones", kOptional},
      },
      FieldTable<F>{
          {"amplitude_m", &F::amplitude_m, "m", above(0), "height range of the heightfield"},
          {"region_m", &F::region_m, "m", {}, "[x0, x1, y0, y1], x0 < x1, y0 < y1"},
          {"seed", &F::seed, "", kSeedRange, "height seed; default from the scenario's seed", kOptional},
          {"cell_m", &F::cell_m, "m", at_least(0.005), "heightfield grid spacing", kOptional},
          {"feature_m", &F::feature_m, "m", at_least(0.01), "spacing of the random control points", kOptional},
      },
  };
  return t;
}

const FieldTable<CommandEntry>& command_fields() {
  using S = CommandEntry;
  static const FieldTable<S> t = {
      {"t_s", &S::t_s, "s", at_least(0), "when the entry takes effect (entries in time order)"},
      {"gait", Choice<S>{gait_names(), [](S& c, std::size_t i) { c.gait = static_cast<GaitId>(i); }, "gait"}, "", {},
       "gait by name (config/gaits.yaml)", kOptional},
      {"vx_mps", &S::vx_mps, "m/s", closed(-10, 10), "forward speed, heading frame"},
      {"vy_mps", &S::vy_mps, "m/s", closed(-5, 5), "lateral speed, heading frame"},
      {"yaw_rate_dps", &S::yaw_rate_dps, "deg/s", closed(-1000, 1000), "turn rate"},
      {"body_height_m", &S::body_height_m, "m", config::left_open(0, 2), "trunk height"},
      {"swing_height_m", &S::swing_height_m, "m", closed(0, 0.5), "foot lift"},
      {"stance_width_m", &S::stance_width_m, "m", closed(0, 2), "lateral foot spacing"},
      {"ramp_s", &S::ramp_s, "s", closed(0, 3600), "linear ramp from the previous values; default 0", kOptional},
  };
  return t;
}

const FieldTable<Disturbance>& disturbance_fields() {
  using S = Disturbance;
  static const FieldTable<S> t = {
      {"t_s", &S::t_s, "s", at_least(0), "start time"},
      {"type", Choice<S>{{"push"}, [](S&, std::size_t) {}, "disturbance type"}, "", {}, "the kind of disturbance"},
      {"force_N", &S::force_N, "N", {}, "force on the trunk (any finite value: tests push the physics to divergence)"},
      {"duration_s", &S::duration_s, "s", config::left_open(0, 60), "how long the force acts"},
      {"point_body_m", &S::point_body_m, "m", {}, "application point, body frame; default the COM", kOptional},
      {"frame", Choice<S>{{"world", "body"}, [](S& d, std::size_t i) { d.force_in_body_frame = i == 1; }, "frame"}, "",
       {}, "frame of force_N; default world", kOptional},
  };
  return t;
}

const FieldTable<WindowExpect>& window_fields() {
  using S = WindowExpect;
  static const FieldTable<S> t = {
      {"from_s", &S::from_s, "s", at_least(0), "window start"},
      {"to_s", &S::to_s, "s", {}, "window end, > from_s"},
      {"vx_mps", &S::vx_mps, "m/s", {}, "mean forward speed, heading frame"},
      {"vy_mps", &S::vy_mps, "m/s", {}, "mean lateral speed, heading frame"},
      {"yaw_rate_dps", &S::yaw_rate_dps, "deg/s", {}, "mean turn rate"},
      {"z_m", &S::z_m, "m", {}, "mean trunk COM height, world"},
      {"height_m", &S::height_m, "m", {}, "mean trunk COM height above the terrain under it"},
      {"roll_deg", &S::roll_deg, "deg", {}, "mean roll"},
      {"pitch_deg", &S::pitch_deg, "deg", {}, "mean pitch"},
      {"max_abs_roll_deg", &S::max_abs_roll_deg, "deg", above(0), "largest |roll| in the window"},
      {"max_abs_pitch_deg", &S::max_abs_pitch_deg, "deg", above(0), "largest |pitch| in the window"},
      {"airborne_fraction", &S::airborne_fraction, "", {}, "fraction of the window with no foot on the ground (true contacts): a gait with flight phases flies"},
  };
  return t;
}

const FieldTable<Expectations>& expect_fields() {
  using S = Expectations;
  static const FieldTable<S> t = {
      {"no_fall", &S::no_fall, "", {}, "the trunk must not fall; default true (false: a fall is allowed)", kOptional},
      {"max_abs_roll_deg", &S::max_abs_roll_deg, "deg", above(0), "largest |roll| over the run"},
      {"max_abs_pitch_deg", &S::max_abs_pitch_deg, "deg", above(0), "largest |pitch| over the run"},
      {"min_x_m", &S::min_x_m, "m", {}, "final trunk x at least"},
      {"max_x_m", &S::max_x_m, "m", {}, "final trunk x at most"},
      {"min_y_m", &S::min_y_m, "m", {}, "final trunk y at least"},
      {"max_y_m", &S::max_y_m, "m", {}, "final trunk y at most"},
      {"min_z_m", &S::min_z_m, "m", {}, "final trunk z at least"},
      {"max_z_m", &S::max_z_m, "m", {}, "final trunk z at most"},
      {"final_yaw_deg", &S::final_yaw_deg, "deg", {}, "final yaw"},
      {"max_mpc_failures", &S::max_mpc_failures, "", at_least(0), "MPC solves allowed to fail"},
  };
  return t;
}

/// The keys of `table` followed by `more` (the section's subsections), for check_keys.
template <class S>
std::vector<std::string> keys_and(const FieldTable<S>& table, const std::vector<std::string>& more) {
  std::vector<std::string> keys = config::keys_of(table);
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

/// Reads a section that holds exactly the keys of `table`.
template <class S>
S read_section(const YamlMap& m, const FieldTable<S>& table, S out = {}) {
  m.check_keys(config::keys_of(table));
  config::read_fields(m, table, out);
  return out;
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

void check_region(const YamlMap& m, const F& f) {
  const auto& r = f.region_m;
  if (!(r[0] < r[1]) || !(r[2] < r[3])) m.fail("region_m", "expected [x0, x1, y0, y1] with x0 < x1 and y0 < y1");
}

sim::TerrainFeature read_feature(const YamlMap& m, std::uint64_t default_seed) {
  sim::TerrainFeature f;
  f.seed = default_seed;
  config::read_fields(m, feature_type_field(), f);
  const FieldTable<F>& table = feature_fields()[static_cast<std::size_t>(f.type)];
  m.check_keys(keys_and(feature_type_field(), config::keys_of(table)));
  config::read_fields(m, table, f);
  if (f.type == sim::TerrainFeatureType::kDebris || f.type == sim::TerrainFeatureType::kRough) check_region(m, f);
  if (f.type == sim::TerrainFeatureType::kRough) {
    const double cells = (f.region_m[1] - f.region_m[0]) * (f.region_m[3] - f.region_m[2]) / (f.cell_m * f.cell_m);
    if (cells > 4e6) m.fail("region_m", "expected a region of at most 4 million heightfield cells (raise cell_m)");
  }
  return f;
}

sim::TerrainSpec read_terrain(const YamlMap& t, std::uint64_t seed) {
  t.check_keys(keys_and(terrain_fields(), {"features"}));
  sim::TerrainSpec spec;
  config::read_fields(t, terrain_fields(), spec);
  const std::vector<YAML::Node> features = read_list(t, "features");
  for (std::size_t i = 0; i < features.size(); ++i)
    spec.features.push_back(
        read_feature(YamlMap(features[i], t.file(), index_path(t.field("features"), i)), seed * 1000 + i + 1));
  return spec;
}

WindowExpect read_window(const YamlMap& m) {
  const WindowExpect w = read_section(m, window_fields());
  if (!(w.to_s > w.from_s)) m.fail("to_s", "expected to_s > from_s");
  return w;
}

Expectations read_expect(const YamlMap& m) {
  m.check_keys(keys_and(expect_fields(), {"windows"}));
  Expectations e;
  config::read_fields(m, expect_fields(), e);
  const std::vector<YAML::Node> windows = read_list(m, "windows");
  for (std::size_t i = 0; i < windows.size(); ++i)
    e.windows.push_back(read_window(YamlMap(windows[i], m.file(), index_path(m.field("windows"), i))));
  return e;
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
      // an index one past the end appends an entry: a copy of the last one (a new command that
      // starts as the previous one, to be changed field by field), or an empty mapping when the
      // list is empty or absent
      if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Sequence);
      if (next.IsSequence() && indices[k] == next.size())
        next.push_back(next.size() > 0 ? YAML::Clone(next[next.size() - 1]) : YAML::Node(YAML::NodeType::Map));
      if (!next.IsSequence() || indices[k] >= next.size())
        throw YamlError(file, key, "--set: " + done + " has no entry [" + std::to_string(indices[k]) + "] (it has " +
                                       std::to_string(next.IsSequence() ? next.size() : 0) +
                                       "; an index equal to that count appends one)");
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
  root.check_keys(keys_and(top_level_fields(), kSections));
  s.robot = "cheetah3";
  config::read_fields(root, top_level_fields(), s);
  static const std::regex name_ok("[A-Za-z0-9_.-]+");
  if (!std::regex_match(s.name, name_ok) || s.name == "." || s.name == "..")
    root.fail("name", "expected a folder-safe name (letters, digits, '_', '-', '.')");
  s.robot_path = resolve_robot(root, s.robot);
}

/// The --set assignment (the last one) that wrote `field` or a section containing it, or "".
std::string assignment_for_field(const std::string& field, const std::vector<std::string>& assignments) {
  for (auto it = assignments.rbegin(); it != assignments.rend(); ++it) {
    const std::string key = it->substr(0, it->find('='));
    if (key.empty()) continue;
    const bool inside = field.size() > key.size() && field.compare(0, key.size(), key) == 0 &&
                        (field[key.size()] == '.' || field[key.size()] == '[');
    if (field == key || inside) return *it;
  }
  return "";
}

Scenario read_scenario(const YAML::Node& doc, const std::string& path);

/// A scenario document (a file's or a text's) with the --set assignments applied, read.
Scenario read_assigned(YAML::Node doc, const std::string& path, const std::vector<std::string>& assignments) {
  if (!doc.IsMap()) throw YamlError(path, "", "expected a mapping of scenario fields at the top level");
  for (const std::string& a : assignments) apply_assignment(doc, path, a);
  try {
    return read_scenario(doc, path);
  } catch (const YamlError& e) {
    // a value that came from the command line has no line in the file: name the argument
    const std::string a = assignment_for_field(e.field(), assignments);
    if (a.empty()) throw;
    throw YamlError(path + " (--set '" + a + "')", e.field(), e.problem());
  }
}

Scenario read_scenario(const YAML::Node& doc, const std::string& path) {
  const YamlMap root(doc, path, "");
  Scenario s;
  s.file = path;
  read_top_level(root, s);
  if (root.has("robot_overrides")) s.robot_overrides = read_section(root.map("robot_overrides"), robot_override_fields());
  if (root.has("controller_overrides")) {
    const YamlMap co = root.map("controller_overrides");
    flatten_settings(co.node(), "controller_overrides", path, s.controller_overrides);
  }
  if (root.has("terrain")) s.terrain = read_terrain(root.map("terrain"), s.seed);
  const std::vector<YAML::Node> commands = read_list(root, "commands");
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const YamlMap m(commands[i], path, index_path("commands", i));
    s.commands.push_back(read_section(m, command_fields()));
    if (i > 0 && s.commands[i].t_s < s.commands[i - 1].t_s)
      m.fail("t_s", "expected commands in time order (t_s >= the previous entry's)");
  }
  const std::vector<YAML::Node> disturbances = read_list(root, "disturbances");
  for (std::size_t i = 0; i < disturbances.size(); ++i)
    s.disturbances.push_back(
        read_section(YamlMap(disturbances[i], path, index_path("disturbances", i)), disturbance_fields()));
  if (root.has("expect")) s.expect = read_expect(root.map("expect"));
  return s;
}

}  // namespace

std::vector<config::FieldDoc> scenario_field_docs() {
  std::vector<config::FieldDoc> d;
  config::document_fields(top_level_fields(), "", d);
  config::document_fields(robot_override_fields(), "robot_overrides", d);
  d.push_back({"controller_overrides.<key>", "a value of that key (optional)", "",
               "overrides a key of config/controller.yaml (dotted, as `cmpc config` lists them)"});
  config::document_fields(terrain_fields(), "terrain", d);
  config::document_fields(feature_type_field(), "terrain.features[]", d);
  for (std::size_t i = 0; i < feature_fields().size(); ++i)
    config::document_fields(feature_fields()[i], std::string("terrain.features[") + kFeatureNames[i] + "]", d);
  config::document_fields(command_fields(), "commands[]", d);
  config::document_fields(disturbance_fields(), "disturbances[]", d);
  config::document_fields(expect_fields(), "expect", d);
  config::document_fields(window_fields(), "expect.windows[]", d);
  return d;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& assignments) {
  try {
    return read_assigned(load_yaml_file(path), path, assignments);
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, path);  // a reader that missed a check: still bad input, in this file
  }
}

Scenario load_scenario_text(const std::string& yaml_text, const std::string& file,
                            const std::vector<std::string>& assignments) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw YamlError(file, "", "malformed YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : -1);
  }
  try {
    return read_assigned(doc, file, assignments);
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, file);
  }
}

}  // namespace cmpc::scenario
