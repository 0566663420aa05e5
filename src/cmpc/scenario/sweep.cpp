#include "cmpc/scenario/sweep.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "cmpc/control/safety.hpp"
#include "cmpc/config/envelope_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/robot/robot_model.hpp"
#include "cmpc/scenario/draws.hpp"
#include "cmpc/scenario/run_outputs.hpp"
#include "cmpc/scenario/runner.hpp"

namespace cmpc::scenario {

namespace {

Range default_push_window(const Scenario& sc) {
  // From 0.5 s after the last command settles (its ramp done) to 1.5 s before the end.
  double settled = 0.0;
  for (const CommandEntry& c : sc.commands) settled = std::max(settled, c.t_s + c.ramp_s);
  const double lo = settled + 0.5, hi = sc.duration_s - 1.5;
  if (hi > lo) return {lo, hi};
  return {0.5 * sc.duration_s, 0.5 * sc.duration_s};
}

const char* const kDirections[4] = {"front", "back", "left", "right"};
const Vec3 kDirectionVectors[4] = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)};

}  // namespace

std::optional<unsigned> parse_vary(const std::string& text) {
  unsigned flags = 0;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ',')) {
    if (word == "push") flags |= kVaryPush;
    else if (word == "friction") flags |= kVaryFriction;
    else if (word == "payload") flags |= kVaryPayload;
    else if (word == "terrain_seed") flags |= kVaryTerrainSeed;
    else if (word == "noise") flags |= kVaryNoise;
    else if (word == "all") flags |= kVaryAll;
    else if (word == "operator") flags |= kVaryOperator;
    else return std::nullopt;
  }
  if (flags == 0) return std::nullopt;
  return flags;
}

std::string vary_name(unsigned vary) {
  if ((vary & kVaryAll) == kVaryAll) return "all";
  std::string s;
  auto add = [&](unsigned flag, const char* name) {
    if (!(vary & flag)) return;
    if (!s.empty()) s += ',';
    s += name;
  };
  add(kVaryPush, "push");
  add(kVaryFriction, "friction");
  add(kVaryPayload, "payload");
  add(kVaryTerrainSeed, "terrain_seed");
  add(kVaryNoise, "noise");
  add(kVaryOperator, "operator");
  return s;
}

std::string vary_conflict(unsigned vary) {
  if ((vary & kVaryOperator) && (vary & (kVaryPush | kVaryFriction | kVaryTerrainSeed)))
    return "operator draws its own pushes, friction and terrain: it combines with noise and payload only";
  return "";
}

SweepRobot load_sweep_robot(const Scenario& base, const SweepSpec& spec) {
  const RobotModel robot = load_robot_model(base.robot_path);
  SweepRobot r;
  r.mass_kg = robot.total_mass_kg();
  r.nominal_body_height_m = robot.nominal_body_height_m;
  if (spec.vary & kVaryOperator) {
    if (robot.envelope_file.empty())
      throw std::invalid_argument("--vary operator: the robot " + robot.name + " (" + base.robot_path +
                                  ") has no envelope file (its `envelope:` key): the random operator draws its "
                                  "commands inside the envelope (robots/envelopes/<robot>.yaml, tools/envelope.py)");
    r.envelope = load_envelope(robot.envelope_file, robot.name);
  }
  return r;
}

Variant make_variant(const Scenario& base, const SweepSpec& spec, int index, double robot_mass_kg) {
  if (spec.vary & kVaryOperator) throw std::invalid_argument("make_variant: --vary operator needs the robot's envelope");
  SweepRobot robot;
  robot.mass_kg = robot_mass_kg;
  return make_variant(base, spec, index, robot);
}

Variant make_variant(const Scenario& base, const SweepSpec& spec, int index, const SweepRobot& robot) {
  const double robot_mass_kg = robot.mass_kg;
  // Every draw is taken whatever `vary` says, in a fixed order: variant i's push is the same
  // whether or not friction varies too.
  Draws d(spec.seed * 0xD1B54A32D192ED03ull + static_cast<std::uint64_t>(index) + 1);
  Variant v;
  v.index = index;
  v.seed = d.next() >> 33;  // < 2^31: usable as `cmpc run --seed`
  const Range window = spec.push_window_s.value_or(default_push_window(base));
  const double push_t = d.uniform(window);
  const double impulse = d.uniform() * spec.push_speed_mps * robot_mass_kg;
  const int direction = static_cast<int>(d.next() % 4);
  const double friction = d.uniform(spec.friction_range);
  const double payload = d.uniform(spec.payload_range_kg);
  const std::uint64_t terrain_seed = d.next() >> 33;
  const std::uint64_t program_seed = d.next();
  if (spec.vary & kVaryOperator) {
    if (!robot.envelope.present()) throw std::invalid_argument("make_variant: --vary operator needs the robot's envelope");
    OperatorSpec os = spec.operator_spec;
    os.length_scale = robot.nominal_body_height_m / kOperatorReferenceHeight_m;
    v.program = make_operator_program(robot.envelope, os, robot.mass_kg, robot.nominal_body_height_m, program_seed);
    OperatorTags tags;
    tags.terrain = v.program->terrain_class;
    tags.gaits = v.program->gaits;
    tags.events = v.program->events;
    tags.pushes = static_cast<int>(v.program->pushes.size());
    tags.duration_s = v.program->duration_s;
    v.op = tags;
    v.friction = v.program->terrain.friction;  // what the run stands on (runs.csv's friction)
  }
  if (spec.vary & kVaryPush) {
    v.push = true;
    v.push_t_s = push_t;
    v.push_impulse_Ns = impulse;
    v.push_direction = kDirections[direction];
    v.push_force_body_N = kDirectionVectors[direction] * (impulse / spec.push_duration_s);
  }
  if (spec.vary & kVaryFriction) v.friction = friction;
  if (spec.vary & kVaryPayload) v.payload_kg = payload;
  if (spec.vary & kVaryTerrainSeed) v.terrain_seed = terrain_seed;
  (void)base;
  return v;
}

Scenario apply_variant(const Scenario& base, const Variant& v) {
  Scenario s = v.program ? apply_operator_program(base, *v.program) : base;
  s.seed = v.seed;
  if (v.push) {
    Disturbance d;
    d.t_s = v.push_t_s;
    d.duration_s = v.push_impulse_Ns > 0 ? v.push_impulse_Ns / std::max(1e-9, v.push_force_body_N.norm()) : 0.1;
    d.force_N = v.push_force_body_N;
    d.force_in_body_frame = true;
    s.disturbances.push_back(d);
  }
  if (v.friction) s.terrain.friction = *v.friction;
  if (v.payload_kg) s.robot_overrides.payload_kg = *v.payload_kg;
  if (v.terrain_seed) {
    std::uint64_t k = 0;
    for (sim::TerrainFeature& f : s.terrain.features) f.seed = *v.terrain_seed + 7919 * k++;
  }
  return s;
}

Interval wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(successes) / n, z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::array<int, 2> shard_range(int runs, int index, int count) {
  const long long lo = static_cast<long long>(runs) * index / count;
  const long long hi = static_cast<long long>(runs) * (index + 1) / count;
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

std::vector<RunRecord> worst_cases(std::vector<RunRecord> r, std::size_t count) {
  std::stable_sort(r.begin(), r.end(), [](const RunRecord& a, const RunRecord& b) {
    if (a.survived != b.survived) return !a.survived;
    if (!a.survived) return a.fall_time_s < b.fall_time_s;
    return std::max(a.max_abs_roll_deg, a.max_abs_pitch_deg) > std::max(b.max_abs_roll_deg, b.max_abs_pitch_deg);
  });
  if (r.size() > count) r.resize(count);
  return r;
}

std::vector<SurvivalRow> survival_table(const std::vector<RunRecord>& records) {
  std::vector<SurvivalRow> rows;
  auto add = [&](const std::string& group, const std::string& name, auto member) {
    SurvivalRow row{group, name, 0, 0, {}};
    for (const RunRecord& r : records)
      if (member(r)) {
        ++row.runs;
        row.survived += r.survived;
      }
    row.ci = wilson_interval(row.survived, row.runs);
    if (row.runs > 0 || group == "overall") rows.push_back(row);
  };
  add("overall", "all", [](const RunRecord&) { return true; });
  for (int g = 0; g < kNumGaits; ++g)
    add("gait", std::string(kGaitNames[g]), [g](const RunRecord& r) { return r.variant.op && (r.variant.op->gaits >> g & 1u); });
  for (int c = 0; c < kNumTerrainClasses; ++c)
    add("terrain", terrain_class_name(static_cast<TerrainClass>(c)),
        [c](const RunRecord& r) { return r.variant.op && static_cast<int>(r.variant.op->terrain) == c; });
  for (int e = 0; e < kNumOperatorEventTypes; ++e)
    add("event", operator_event_name(static_cast<OperatorEventType>(e)),
        [e](const RunRecord& r) { return r.variant.op && (r.variant.op->events >> e & 1u); });
  return rows;
}

// --- runs.csv ------------------------------------------------------------------------------------

namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string csv_text(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return s;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::stringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool flag(const std::string& s) {
  if (s != "0" && s != "1") throw std::invalid_argument("expected 0 or 1, got '" + s + "'");
  return s == "1";
}

/// One runs.csv column: its name, how a record writes it and how a field reads back into one.
/// Columns are read in order, so a reader may look at the columns before it (push, fell).
struct CsvColumn {
  const char* name;
  std::string (*write)(const RunRecord& r);
  void (*read)(const std::string& field, RunRecord& r);
};

// Columns that are one member of RunRecord: 0/1 flags, counts, numbers.
template <bool RunRecord::*M>
constexpr CsvColumn flag_column(const char* name) {
  return {name, [](const RunRecord& r) { return std::string(r.*M ? "1" : "0"); },
          [](const std::string& f, RunRecord& r) { r.*M = flag(f); }};
}
template <int RunRecord::*M>
constexpr CsvColumn count_column(const char* name) {
  return {name, [](const RunRecord& r) { return std::to_string(r.*M); },
          [](const std::string& f, RunRecord& r) { r.*M = std::stoi(f); }};
}
template <double RunRecord::*M>
constexpr CsvColumn number_column(const char* name) {
  return {name, [](const RunRecord& r) { return num(r.*M); },
          [](const std::string& f, RunRecord& r) { r.*M = std::stod(f); }};
}

const CsvColumn kCsvColumns[] = {
    {"index", [](const RunRecord& r) { return std::to_string(r.variant.index); },
     [](const std::string& f, RunRecord& r) { r.variant.index = std::stoi(f); }},
    {"seed", [](const RunRecord& r) { return std::to_string(r.variant.seed); },
     [](const std::string& f, RunRecord& r) { r.variant.seed = std::stoull(f); }},
    {"push_t_s", [](const RunRecord& r) { return r.variant.push ? num(r.variant.push_t_s) : ""; },
     [](const std::string& f, RunRecord& r) {
       r.variant.push = !f.empty();
       if (r.variant.push) r.variant.push_t_s = std::stod(f);
     }},
    {"push_impulse_Ns", [](const RunRecord& r) { return r.variant.push ? num(r.variant.push_impulse_Ns) : ""; },
     [](const std::string& f, RunRecord& r) { r.variant.push_impulse_Ns = r.variant.push ? std::stod(f) : 0.0; }},
    {"push_direction", [](const RunRecord& r) { return r.variant.push_direction; },
     [](const std::string& f, RunRecord& r) { r.variant.push_direction = r.variant.push ? f : ""; }},
    {"push_fx_body_N", [](const RunRecord& r) { return r.variant.push ? num(r.variant.push_force_body_N.x()) : ""; },
     [](const std::string& f, RunRecord& r) { r.variant.push_force_body_N.x() = r.variant.push ? std::stod(f) : 0.0; }},
    {"push_fy_body_N", [](const RunRecord& r) { return r.variant.push ? num(r.variant.push_force_body_N.y()) : ""; },
     [](const std::string& f, RunRecord& r) { r.variant.push_force_body_N.y() = r.variant.push ? std::stod(f) : 0.0; }},
    {"friction", [](const RunRecord& r) { return r.variant.friction ? num(*r.variant.friction) : ""; },
     [](const std::string& f, RunRecord& r) { if (!f.empty()) r.variant.friction = std::stod(f); }},
    {"payload_kg", [](const RunRecord& r) { return r.variant.payload_kg ? num(*r.variant.payload_kg) : ""; },
     [](const std::string& f, RunRecord& r) { if (!f.empty()) r.variant.payload_kg = std::stod(f); }},
    {"terrain_seed",
     [](const RunRecord& r) { return r.variant.terrain_seed ? std::to_string(*r.variant.terrain_seed) : ""; },
     [](const std::string& f, RunRecord& r) { if (!f.empty()) r.variant.terrain_seed = std::stoull(f); }},
    flag_column<&RunRecord::survived>("survived"),
    flag_column<&RunRecord::completed>("completed"),
    flag_column<&RunRecord::fell>("fell"),
    {"fall_time_s", [](const RunRecord& r) { return r.fell ? num(r.fall_time_s) : ""; },
     [](const std::string& f, RunRecord& r) { r.fall_time_s = r.fell ? std::stod(f) : 0.0; }},
    {"fall_reason", [](const RunRecord& r) { return csv_text(r.fall_reason); },
     [](const std::string& f, RunRecord& r) { r.fall_reason = f; }},
    flag_column<&RunRecord::diverged>("diverged"),
    flag_column<&RunRecord::safe_mode>("safe_mode"),
    flag_column<&RunRecord::expect_passed>("expect_passed"),
    flag_column<&RunRecord::error>("error"),
    number_column<&RunRecord::max_abs_roll_deg>("max_abs_roll_deg"),
    number_column<&RunRecord::max_abs_pitch_deg>("max_abs_pitch_deg"),
    count_column<&RunRecord::mpc_failures>("mpc_failures"),
    count_column<&RunRecord::mpc_qp_failures>("mpc_qp_failures"),
    count_column<&RunRecord::mpc_overruns>("mpc_overruns"),
    number_column<&RunRecord::wall_time_s>("wall_time_s"),
    // --vary operator (empty otherwise); read after `fell` and `survived`
    {"duration_s", [](const RunRecord& r) { return r.variant.op ? num(r.variant.op->duration_s) : ""; },
     [](const std::string& f, RunRecord& r) {
       if (f.empty()) return;
       r.variant.op = OperatorTags{};
       r.variant.op->duration_s = std::stod(f);
     }},
    {"op_terrain", [](const RunRecord& r) { return r.variant.op ? std::string(terrain_class_name(r.variant.op->terrain)) : ""; },
     [](const std::string& f, RunRecord& r) {
       if (r.variant.op && !parse_terrain_class(f, r.variant.op->terrain))
         throw std::invalid_argument("unknown terrain class '" + f + "'");
     }},
    {"op_gaits", [](const RunRecord& r) { return r.variant.op ? gait_set_text(r.variant.op->gaits) : ""; },
     [](const std::string& f, RunRecord& r) {
       if (r.variant.op && !parse_gait_set(f, r.variant.op->gaits)) throw std::invalid_argument("unknown gait in '" + f + "'");
     }},
    {"op_events", [](const RunRecord& r) { return r.variant.op ? event_set_text(r.variant.op->events) : ""; },
     [](const std::string& f, RunRecord& r) {
       if (r.variant.op && !parse_event_set(f, r.variant.op->events)) throw std::invalid_argument("unknown event in '" + f + "'");
     }},
    {"op_pushes", [](const RunRecord& r) { return r.variant.op ? std::to_string(r.variant.op->pushes) : ""; },
     [](const std::string& f, RunRecord& r) { if (r.variant.op) r.variant.op->pushes = std::stoi(f); }},
    {"fall_event", [](const RunRecord& r) { return r.fall_event ? std::string(operator_event_name(r.fall_event->type)) : ""; },
     [](const std::string& f, RunRecord& r) {
       if (f.empty()) return;
       r.fall_event = OperatorEvent{};
       if (!parse_operator_event(f, r.fall_event->type)) throw std::invalid_argument("unknown event '" + f + "'");
     }},
    {"fall_event_gait", [](const RunRecord& r) { return r.fall_event ? std::string(gait_name(r.fall_event->gait)) : ""; },
     [](const std::string& f, RunRecord& r) {
       if (!r.fall_event) return;
       const std::optional<GaitId> g = parse_gait(f);
       if (!g) throw std::invalid_argument("unknown gait '" + f + "'");
       r.fall_event->gait = *g;
     }},
    {"fall_event_t_s", [](const RunRecord& r) { return r.fall_event ? num(r.fall_event->t_s) : ""; },
     [](const std::string& f, RunRecord& r) { if (r.fall_event) r.fall_event->t_s = std::stod(f); }},
    {"fall_event_before_s", [](const RunRecord& r) { return r.fall_event ? num(r.fall_event_before_s) : ""; },
     [](const std::string& f, RunRecord& r) { if (r.fall_event) r.fall_event_before_s = std::stod(f); }},
};
constexpr std::size_t kCsvColumnCount = std::size(kCsvColumns);

std::string csv_header() {
  std::string h;
  for (const CsvColumn& c : kCsvColumns) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

}  // namespace

void write_runs_csv(const std::string& path, const std::vector<RunRecord>& records) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << csv_header() << "\n";
  for (const RunRecord& r : records) {
    for (std::size_t i = 0; i < kCsvColumnCount; ++i) f << (i ? "," : "") << kCsvColumns[i].write(r);
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::vector<RunRecord> read_runs_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::string line;
  if (!std::getline(f, line) || line != csv_header())
    throw std::runtime_error(path + ":1: not a runs.csv of cmpc sweep (unexpected header)");
  std::vector<RunRecord> out;
  int line_no = 1;
  while (std::getline(f, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> c = split_csv(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (c.size() != kCsvColumnCount)
      throw std::runtime_error(where + ": expected " + std::to_string(kCsvColumnCount) + " fields, got " +
                               std::to_string(c.size()));
    RunRecord r;
    std::size_t i = 0;
    try {
      for (; i < kCsvColumnCount; ++i) kCsvColumns[i].read(c[i], r);
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": malformed row (" + kCsvColumns[i].name + ": " + e.what() + ")");
    }
    out.push_back(r);
  }
  return out;
}

// --- sweep.json ----------------------------------------------------------------------------------

void write_sweep_meta(const std::string& path, const SweepMeta& m, const std::vector<RunRecord>* records) {
  nlohmann::ordered_json j;
  j["scenario_file"] = m.scenario_file;
  j["scenario"] = m.scenario_name;
  j["sets"] = m.sets;
  j["runs"] = m.spec.runs;
  j["vary"] = vary_name(m.spec.vary);
  j["seed"] = m.spec.seed;
  j["push_speed_mps"] = m.spec.push_speed_mps;
  j["push_duration_s"] = m.spec.push_duration_s;
  j["push_window_s"] = m.spec.push_window_s ? nlohmann::json(*m.spec.push_window_s) : nlohmann::json(nullptr);
  j["friction_range"] = m.spec.friction_range;
  j["payload_range_kg"] = m.spec.payload_range_kg;
  if (m.spec.vary & kVaryOperator) j["operator_terrain_weights"] = m.spec.operator_spec.terrain_weights;
  j["shard"] = {m.shard_index + 1, m.shard_count};
  if (m.merged_slices > 0) j["merged_slices"] = m.merged_slices;
  if (records) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const SurvivalRow& r : survival_table(*records))
      rows.push_back({{"group", r.group}, {"name", r.name}, {"survived", r.survived}, {"runs", r.runs},
                      {"ci95", {rounded(r.ci.lo, 1e4), rounded(r.ci.hi, 1e4)}}});
    j["survival"] = rows;
  }
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

SweepMeta read_sweep_meta(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open");
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    SweepMeta m;
    m.scenario_file = j.at("scenario_file").get<std::string>();
    m.scenario_name = j.at("scenario").get<std::string>();
    m.sets = j.at("sets").get<std::vector<std::string>>();
    m.spec.runs = j.at("runs").get<int>();
    const auto vary = parse_vary(j.at("vary").get<std::string>());
    if (!vary) throw std::runtime_error("unknown vary");
    m.spec.vary = *vary;
    m.spec.seed = j.at("seed").get<std::uint64_t>();
    m.spec.push_speed_mps = j.at("push_speed_mps").get<double>();
    m.spec.push_duration_s = j.at("push_duration_s").get<double>();
    if (!j.at("push_window_s").is_null()) m.spec.push_window_s = j.at("push_window_s").get<Range>();
    m.spec.friction_range = j.at("friction_range").get<Range>();
    m.spec.payload_range_kg = j.at("payload_range_kg").get<Range>();
    if (j.contains("operator_terrain_weights"))
      m.spec.operator_spec.terrain_weights =
          j.at("operator_terrain_weights").get<std::array<double, kNumTerrainClasses>>();
    m.shard_index = j.at("shard").at(0).get<int>() - 1;
    m.shard_count = j.at("shard").at(1).get<int>();
    m.merged_slices = j.value("merged_slices", 0);
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a sweep.json of cmpc sweep (" + e.what() + ")");
  }
}

// --- running -------------------------------------------------------------------------------------

namespace {

RunRecord run_variant(const Scenario& base, const Variant& v, const SweepOptions& opt) {
  RunRecord rec;
  rec.variant = v;
  const Scenario sc = apply_variant(base, v);
  RunOptions ro;
  ro.log_hz = opt.log_hz;
  ro.record_log = !opt.out_dir.empty();
  try {
    const RunResult r = run_scenario(sc, ro);
    if (!opt.out_dir.empty()) write_run_outputs(r, opt.out_dir + "/runs/" + std::to_string(v.index));
    const RunMetrics& m = r.metrics;
    const std::optional<double>& safe_mode_t = m.safety.safe_mode_time_s;
    rec.completed = m.completed;
    rec.fell = m.fell;
    rec.diverged = m.diverged;
    rec.fall_time_s = m.fall_time_s;
    rec.fall_reason = m.fall_reason;
    rec.expect_passed = m.passed;
    rec.safe_mode = safe_mode_t.has_value();
    // as summary.json reports them (rounded to 0.001)
    rec.max_abs_roll_deg = rounded(m.max_abs_roll_deg, 1e3).get<double>();
    rec.max_abs_pitch_deg = rounded(m.max_abs_pitch_deg, 1e3).get<double>();
    rec.mpc_failures = m.mpc.failures;
    rec.mpc_qp_failures = m.mpc.qp_failures;
    rec.mpc_overruns = m.mpc.overruns;
    rec.wall_time_s = m.wall_time_s;
    if (rec.safe_mode && !rec.fell)
      rec.fall_reason = "safe mode (" + std::string(safe_mode_reason_name(m.safety.counters.safe_mode_reason)) + ")";
    if (rec.diverged && rec.fall_reason.empty()) rec.fall_reason = "simulation diverged";
    rec.survived = m.completed && !m.fell && !m.diverged && !rec.safe_mode;
    if (rec.safe_mode && !rec.fell) rec.fall_time_s = rounded(*safe_mode_t, 1e3).get<double>();
    if (!rec.survived && v.program) {
      const double t_end = rec.fell || rec.safe_mode ? rec.fall_time_s : m.sim_time_s;
      for (const OperatorEvent& e : v.program->timeline)
        if (e.t_s <= t_end) rec.fall_event = e;
      if (rec.fall_event) rec.fall_event_before_s = t_end - rec.fall_event->t_s;
    }
  } catch (const std::exception& e) {
    rec.error = true;
    rec.fall_reason = std::string("error: ") + e.what();
  }
  return rec;
}

}  // namespace

std::vector<RunRecord> run_sweep(const Scenario& base, const SweepSpec& spec, int first, int last,
                                 const SweepOptions& opt) {
  if (const std::string why = vary_conflict(spec.vary); !why.empty()) throw std::invalid_argument("--vary: " + why);
  const SweepRobot robot = load_sweep_robot(base, spec);
  const int total = std::max(0, last - first);
  std::vector<RunRecord> records(static_cast<std::size_t>(total));
  std::atomic<int> next{0};
  std::mutex done_mutex;
  int done = 0;
  auto worker = [&] {
    for (int k = next++; k < total; k = next++) {
      const Variant v = make_variant(base, spec, first + k, robot);
      records[static_cast<std::size_t>(k)] = run_variant(base, v, opt);
      std::lock_guard<std::mutex> lock(done_mutex);
      ++done;
      if (opt.progress) opt.progress(records[static_cast<std::size_t>(k)], done, total);
    }
  };
  const int jobs = std::clamp(opt.jobs, 1, std::max(1, total));
  std::vector<std::thread> threads;
  for (int i = 1; i < jobs; ++i) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  return records;
}

}  // namespace cmpc::scenario
