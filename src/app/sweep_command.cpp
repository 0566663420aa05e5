// `cmpc sweep SCENARIO.yaml --runs N [--vary ...] [--jobs J] [--out DIR] [--shard i/N]` and
// `cmpc sweep --merge DIR... [--out DIR [--gather-runs]]`: the Monte Carlo robustness sweep
// (src/cmpc/scenario/sweep.hpp), its progress bar, survival rate with a 95% Wilson interval,
// worst cases and runs.csv.
//
// Merge rule for the merge's own output: a --merge folder that is the --out folder itself (the
// same path, or the same folder through another spelling or a link) is skipped with a note when it
// holds an earlier merge (its sweep.json has merged_slices), so `cmpc sweep --merge sweep/* --out
// sweep/all` can be run again; when it is a slice the merge refuses (it would overwrite the slice).
// --gather-runs also copies each slice's runs/<index>/ folders into the --out folder.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "app/command_registry.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/scenario/run_outputs.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/scenario/runner.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/scenario/sweep.hpp"

namespace cmpc::app {

namespace {

namespace sc = cmpc::scenario;

struct SweepArgs {
  std::string scenario;
  int runs = 10;
  std::string vary = "push";
  int jobs = 0;
  std::string out_dir;
  std::string shard;
  long long seed = -1;
  std::vector<std::string> sets;
  std::vector<std::string> merge;
  bool gather_runs = false;
  std::vector<double> push_window_s;
  double push_speed_mps = 1.2;
  double payload_max_kg = sc::SweepSpec{}.payload_range_kg[1];
  std::string operator_terrain;
  int index = -1;
  int worst = 5;
  double min_survival = 0.0;
};

std::string duration_text(double s) {
  char buf[32];
  if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

/// A one-line progress bar on stderr (redrawn in place on a terminal, every 10% otherwise).
class ProgressBar {
 public:
  explicit ProgressBar(int total) : total_(total), tty_(isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}
  void update(int done, int survived) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int decile = total_ > 0 ? 10 * done / total_ : 10;
    if (!tty_ && decile == last_decile_ && done != total_) return;
    last_decile_ = decile;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
    const double eta = done > 0 ? elapsed * (total_ - done) / done : 0.0;
    std::fprintf(stderr, "%s[%s%s] %d/%d  survived %d  elapsed %s  eta %s%s", tty_ ? "\r" : "",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '-').c_str(), done, total_, survived,
                 duration_text(elapsed).c_str(), duration_text(eta).c_str(), tty_ ? "  " : "\n");
    if (tty_ && done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  int total_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
};

std::string describe_variant(const sc::Variant& v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  bool any = false;
  if (v.push) {
    s << "push " << v.push_impulse_Ns << " N s " << v.push_direction << " at " << v.push_t_s << " s";
    any = true;
  }
  if (v.friction) s << (any ? ", " : "") << "friction " << *v.friction, any = true;
  if (v.payload_kg) s << (any ? ", " : "") << "payload " << *v.payload_kg << " kg", any = true;
  if (v.terrain_seed) s << (any ? ", " : "") << "terrain seed " << *v.terrain_seed, any = true;
  if (v.op) {
    s << (any ? ", " : "") << "terrain " << sc::terrain_class_name(v.op->terrain) << ", " << v.op->duration_s
      << " s, gaits " << sc::gait_set_text(v.op->gaits) << ", " << v.op->pushes << (v.op->pushes == 1 ? " push" : " pushes");
    any = true;
  }
  s << (any ? ", " : "") << "seed " << v.seed;
  return s.str();
}

/// Prints the survival rate, its interval and the worst cases; returns the exit code.
/// Creates the --out folder (nothing to do when empty); false, with a message, when it cannot be.
bool make_out_dir(const std::string& dir, const char* command) {
  if (dir.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) std::cerr << command << ": bad input: --out " << dir << ": " << ec.message() << "\n";
  return !ec;
}

/// The survival table of a random-operator sweep (overall, per gait, per terrain, per event type).
void print_survival_table(const std::vector<sc::RunRecord>& records) {
  const std::vector<sc::SurvivalRow> rows = sc::survival_table(records);
  if (rows.size() <= 1) return;
  std::printf("survival by group (95%% CI, Wilson):\n");
  std::string group;
  for (const sc::SurvivalRow& r : rows) {
    if (r.group == "overall") continue;
    if (r.group != group) std::printf("  %s:\n", (group = r.group).c_str());
    std::printf("    %-16s %4d/%-4d = %5.1f%%  (%.1f%% - %.1f%%)\n", r.name.c_str(), r.survived, r.runs,
                100.0 * r.survived / r.runs, 100.0 * r.ci.lo, 100.0 * r.ci.hi);
  }
}

int report(const std::vector<sc::RunRecord>& records, int expected_runs, int worst, double min_survival) {
  int survived = 0, errors = 0, expect_passed = 0;
  double wall = 0.0;
  for (const auto& r : records) {
    survived += r.survived;
    errors += r.error;
    expect_passed += r.expect_passed;
    wall += r.wall_time_s;
  }
  const int n = static_cast<int>(records.size());
  const sc::Interval ci = sc::wilson_interval(survived, n);
  std::printf("survival: %d/%d = %.1f%%  (95%% CI %.1f%% - %.1f%%, Wilson)\n", survived, n,
              n ? 100.0 * survived / n : 0.0, 100.0 * ci.lo, 100.0 * ci.hi);
  std::printf("scenario expectations held in %d/%d runs; run time %.1f s in total\n", expect_passed, n, wall);
  if (errors) std::printf("runs that failed with an error: %d (see runs.csv)\n", errors);
  if (n < expected_runs) std::printf("warning: %d of the sweep's %d runs are missing\n", expected_runs - n, expected_runs);
  print_survival_table(records);
  const auto worst_runs = sc::worst_cases(records, static_cast<std::size_t>(worst));
  if (!worst_runs.empty()) std::printf("worst cases:\n");
  for (const auto& r : worst_runs) {
    std::string what = r.survived ? "survived" : "FAILED at " + std::to_string(r.fall_time_s).substr(0, 5) + " s (" +
                                                     r.fall_reason + ")";
    if (r.error) what = "ERROR " + r.fall_reason;
    if (r.fall_event) {
      char buf[96];
      std::snprintf(buf, sizeof buf, ", %.1f s after %s in %s at %.1f s", r.fall_event_before_s,
                    sc::operator_event_name(r.fall_event->type), std::string(gait_name(r.fall_event->gait)).c_str(),
                    r.fall_event->t_s);
      what += buf;
    }
    std::printf("  #%-4d %s; max |roll| %.1f deg, |pitch| %.1f deg; %s\n", r.variant.index, what.c_str(),
                r.max_abs_roll_deg, r.max_abs_pitch_deg, describe_variant(r.variant).c_str());
  }
  if (n < expected_runs || errors) return kExitFailed;
  return n > 0 && static_cast<double>(survived) / n + 1e-12 >= min_survival ? kExitOk : kExitFailed;
}

bool parse_shard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    index = std::stoi(text.substr(0, slash), &a);
    count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return count >= 1 && index >= 1 && index <= count;
}

int run_one_variant(const SweepArgs& a, const sc::Scenario& base, const sc::SweepSpec& spec) {
  const sc::SweepRobot robot = sc::load_sweep_robot(base, spec);
  const sc::Variant v = sc::make_variant(base, spec, a.index, robot);
  const sc::Scenario s = sc::apply_variant(base, v);
  std::printf("variant #%d: %s\n", v.index, describe_variant(v).c_str());
  if (v.program) {
    std::printf("terrain %s\ntimeline:\n", sc::describe_terrain(*v.program).c_str());
    for (const sc::OperatorEvent& e : v.program->timeline) std::printf("  %s\n", sc::describe_event(e).c_str());
  }
  const std::string out_dir = a.out_dir.empty() ? "out/" + base.name + "-sweep-" + std::to_string(a.index) : a.out_dir;
  const sc::RunResult r = sc::run_scenario(s, sc::RunOptions{});
  sc::write_run_outputs(r, out_dir);
  std::cout << sc::format_human_summary(r.metrics, out_dir);
  return r.metrics.passed ? kExitOk : kExitFailed;
}

int run_sweep_command(const SweepArgs& a) {
  const sc::Scenario base = sc::load_scenario(a.scenario, a.sets);
  const auto vary = sc::parse_vary(a.vary);
  if (!vary) {
    std::cerr << "cmpc sweep: bad input: --vary '" << a.vary
              << "': expected push, friction, payload, terrain_seed, noise, all or operator (comma-separated)\n";
    return kExitBadInput;
  }
  if (const std::string why = sc::vary_conflict(*vary); !why.empty()) {
    std::cerr << "cmpc sweep: bad input: --vary '" << a.vary << "': " << why << "\n";
    return kExitBadInput;
  }
  sc::SweepSpec spec;
  spec.vary = *vary;
  spec.runs = a.runs;
  spec.seed = a.seed >= 0 ? static_cast<std::uint64_t>(a.seed) : base.seed;
  spec.push_speed_mps = a.push_speed_mps;
  spec.payload_range_kg = {0.0, a.payload_max_kg};
  if (!a.operator_terrain.empty()) {
    // only these classes, with their default weights (flat counts double)
    std::array<double, sc::kNumTerrainClasses> w{};
    std::stringstream in(a.operator_terrain);
    std::string word;
    while (std::getline(in, word, ',')) {
      sc::TerrainClass c;
      if (!sc::parse_terrain_class(word, c) || !(spec.vary & sc::kVaryOperator)) {
        std::cerr << "cmpc sweep: bad input: --operator-terrain '" << a.operator_terrain
                  << "': expected, with --vary operator, a comma-separated list of flat, low_friction, slope, rough, "
                     "debris\n";
        return kExitBadInput;
      }
      w[static_cast<int>(c)] = spec.operator_spec.terrain_weights[static_cast<int>(c)];
    }
    spec.operator_spec.terrain_weights = w;
  }
  if (!a.push_window_s.empty()) {
    if (a.push_window_s.size() != 2 || a.push_window_s[0] > a.push_window_s[1] || a.push_window_s[0] < 0) {
      std::cerr << "cmpc sweep: bad input: --push-window-s: expected two times FROM TO with 0 <= FROM <= TO\n";
      return kExitBadInput;
    }
    spec.push_window_s = sc::Range{a.push_window_s[0], a.push_window_s[1]};
  }
  if (a.index >= 0) return run_one_variant(a, base, spec);
  int shard = 1, shards = 1;
  if (!a.shard.empty() && !parse_shard(a.shard, shard, shards)) {
    std::cerr << "cmpc sweep: bad input: --shard '" << a.shard << "': expected i/N with 1 <= i <= N\n";
    return kExitBadInput;
  }
  const auto [first, last] = sc::shard_range(spec.runs, shard - 1, shards);
  sc::SweepOptions opt;
  opt.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.out_dir = a.out_dir;
  if (!make_out_dir(opt.out_dir, "cmpc sweep")) return kExitBadInput;
  std::printf("cmpc sweep %s: runs %d-%d of %d (vary %s, seed %llu), %d jobs\n", base.name.c_str(), first, last - 1,
              spec.runs, sc::vary_name(spec.vary).c_str(), static_cast<unsigned long long>(spec.seed), opt.jobs);
  std::fflush(stdout);
  ProgressBar bar(last - first);
  int survived = 0;
  opt.progress = [&](const sc::RunRecord& r, int done, int) {
    survived += r.survived;
    bar.update(done, survived);
  };
  const std::vector<sc::RunRecord> records = sc::run_sweep(base, spec, first, last, opt);
  if (!opt.out_dir.empty()) {
    sc::SweepMeta meta{a.scenario, base.name, a.sets, spec, shard - 1, shards};
    sc::write_sweep_meta(opt.out_dir + "/sweep.json", meta, &records);
    sc::write_runs_csv(opt.out_dir + "/runs.csv", records);
  }
  const int rc = report(records, last - first, a.worst, a.min_survival);
  if (!opt.out_dir.empty()) std::printf("runs: %s/runs.csv (per-run outputs in %s/runs/<index>/)\n", opt.out_dir.c_str(),
                                        opt.out_dir.c_str());
  return rc;
}

bool same_sweep(const sc::SweepMeta& a, const sc::SweepMeta& b) {
  return a.scenario_file == b.scenario_file && a.sets == b.sets && a.spec.runs == b.spec.runs &&
         a.spec.vary == b.spec.vary && a.spec.seed == b.spec.seed && a.spec.push_speed_mps == b.spec.push_speed_mps &&
         a.spec.push_window_s == b.spec.push_window_s && a.spec.friction_range == b.spec.friction_range &&
         a.spec.payload_range_kg == b.spec.payload_range_kg && a.shard_count == b.shard_count &&
         a.spec.operator_spec.terrain_weights == b.spec.operator_spec.terrain_weights;
}

/// True when `dir` names the folder `out` (an existing folder through any spelling or link, or the
/// same normalised path).
bool same_folder(const std::string& dir, const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && fs::exists(out, ec) && fs::equivalent(dir, out, ec)) return true;
  const fs::path a = fs::weakly_canonical(dir, ec), b = fs::weakly_canonical(out, ec);
  return !ec && a == b;
}

/// The --merge folders to read, in order. The --out folder itself is skipped (with a note on stderr)
/// when it holds an earlier merge (sweep.json says merged_slices); when it is a slice, the merge
/// would overwrite it: nullopt, with a message.
std::optional<std::vector<std::string>> merge_inputs(const SweepArgs& a) {
  std::vector<std::string> dirs;
  for (const std::string& dir : a.merge) {
    if (!a.out_dir.empty() && same_folder(dir, a.out_dir)) {
      std::error_code ec;
      if (std::filesystem::exists(dir + "/sweep.json", ec) && sc::read_sweep_meta(dir + "/sweep.json").merged_slices == 0) {
        std::cerr << "cmpc sweep --merge: bad input: " << dir << " is a slice and the --out folder: the merge would "
                  << "overwrite it (merge into another folder)\n";
        return std::nullopt;
      }
      std::cerr << "cmpc sweep --merge: skipping " << dir << ": it is this merge's --out folder\n";
      continue;
    }
    dirs.push_back(dir);
  }
  return dirs;
}

/// With --gather-runs: every slice has a folder DIR/runs/<index>/ per row of its runs.csv; false,
/// with a message naming the first missing one, when not.
bool run_folders_present(const std::vector<std::pair<std::string, int>>& sources) {
  for (const auto& [dir, index] : sources) {
    const std::filesystem::path from = std::filesystem::path(dir) / "runs" / std::to_string(index);
    std::error_code ec;
    if (!std::filesystem::is_directory(from, ec)) {
      std::cerr << "cmpc sweep --merge: bad input: --gather-runs: " << from.string()
                << "/ is missing (expected one folder runs/<index>/ per row of " << dir << "/runs.csv)\n";
      return false;
    }
  }
  return true;
}

/// Copies every run's folder DIR/runs/<index>/ of the slices into out/runs/<index>/ (replacing what
/// is there); false, with a message, when a copy fails.
bool gather_run_folders(const std::vector<std::pair<std::string, int>>& sources, const std::string& out) {
  namespace fs = std::filesystem;
  for (const auto& [dir, index] : sources) {
    const fs::path from = fs::path(dir) / "runs" / std::to_string(index);
    const fs::path to = fs::path(out) / "runs" / std::to_string(index);
    std::error_code ec;
    fs::remove_all(to, ec);
    fs::create_directories(to.parent_path(), ec);
    if (!ec) fs::copy(from, to, fs::copy_options::recursive, ec);
    if (ec) {
      std::cerr << "cmpc sweep --merge: cannot copy " << from.string() << " to " << to.string() << ": "
                << ec.message() << "\n";
      return false;
    }
  }
  return true;
}

int merge_command(const SweepArgs& a) {
  if (a.gather_runs && a.out_dir.empty()) {
    std::cerr << "cmpc sweep --merge: bad input: --gather-runs needs --out DIR (the runs go to DIR/runs/<index>/)\n";
    return kExitBadInput;
  }
  const std::optional<std::vector<std::string>> maybe_inputs = merge_inputs(a);
  if (!maybe_inputs) return kExitBadInput;
  const std::vector<std::string>& inputs = *maybe_inputs;
  if (inputs.empty()) {
    std::cerr << "cmpc sweep --merge: bad input: no slice to merge (the only --merge folder is the --out folder)\n";
    return kExitBadInput;
  }
  std::optional<sc::SweepMeta> first;
  std::map<int, sc::RunRecord> by_index;
  std::vector<std::pair<std::string, int>> run_sources;  // (slice folder, run index)
  for (const std::string& dir : inputs) {
    const sc::SweepMeta meta = sc::read_sweep_meta(dir + "/sweep.json");
    if (first && !same_sweep(*first, meta)) {
      const sc::SweepMeta& merged = meta.merged_slices > 0 ? meta : *first;
      if (merged.merged_slices > 0)
        std::cerr << "cmpc sweep --merge: bad input: " << (&merged == &meta ? dir : inputs.front())
                  << " holds a merged sweep (a --merge --out folder), not a slice: leave it out of --merge\n";
      else
        std::cerr << "cmpc sweep --merge: bad input: " << dir << " is a slice of a different sweep than "
                  << inputs.front() << " (scenario, --set, runs, vary, seed, ranges or shard count differ)\n";
      return kExitBadInput;
    }
    if (!first) first = meta;
    for (const sc::RunRecord& r : sc::read_runs_csv(dir + "/runs.csv")) {
      if (r.variant.index < 0 || r.variant.index >= meta.spec.runs) {
        std::cerr << "cmpc sweep --merge: bad input: " << dir << "/runs.csv: run index " << r.variant.index
                  << " outside the sweep's 0.." << meta.spec.runs - 1 << "\n";
        return kExitBadInput;
      }
      if (!by_index.emplace(r.variant.index, r).second) {
        std::cerr << "cmpc sweep --merge: bad input: run " << r.variant.index << " appears twice (" << dir << ")\n";
        return kExitBadInput;
      }
      run_sources.emplace_back(dir, r.variant.index);
    }
  }
  std::vector<sc::RunRecord> records;
  for (auto& [i, r] : by_index) records.push_back(r);
  std::printf("cmpc sweep --merge: %zu slices of %s (vary %s, %d runs)\n", inputs.size(), first->scenario_name.c_str(),
              sc::vary_name(first->spec.vary).c_str(), first->spec.runs);
  if (a.gather_runs && !run_folders_present(run_sources)) return kExitBadInput;
  if (!a.out_dir.empty()) {
    if (!make_out_dir(a.out_dir, "cmpc sweep --merge")) return kExitBadInput;
    sc::SweepMeta meta = *first;
    meta.shard_index = 0;
    meta.shard_count = 1;
    meta.merged_slices = static_cast<int>(inputs.size());
    sc::write_sweep_meta(a.out_dir + "/sweep.json", meta, &records);
    sc::write_runs_csv(a.out_dir + "/runs.csv", records);
    if (a.gather_runs && !gather_run_folders(run_sources, a.out_dir)) return kExitFailed;
  }
  const int rc = report(records, first->spec.runs, a.worst, a.min_survival);
  if (!a.out_dir.empty())
    std::printf("runs: %s/runs.csv%s\n", a.out_dir.c_str(),
                a.gather_runs ? (" (per-run outputs in " + a.out_dir + "/runs/<index>/)").c_str() : "");
  return rc;
}

int sweep_main(const SweepArgs& a) {
  try {
    if (!a.merge.empty()) return merge_command(a);
    if (a.scenario.empty()) {
      std::cerr << "cmpc sweep: bad input: expected a scenario file (or --merge DIR...)\n";
      return kExitBadInput;
    }
    return run_sweep_command(a);
  } catch (const YamlError& e) {
    std::cerr << "cmpc sweep: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {  // --vary operator without an envelope file
    std::cerr << "cmpc sweep: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "cmpc sweep: error: " << e.what() << "\n";
    return a.merge.empty() ? kExitFailed : kExitBadInput;
  }
}

void add_sweep(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Monte Carlo robustness sweep: N seeded variants of a scenario, "
                                              "survival rate with a 95% confidence interval");
  cmd->add_option("scenario", a->scenario, "scenario file (YAML)");
  cmd->add_option("--runs", a->runs, "variants in the whole sweep")->capture_default_str()->check(CLI::Range(1, 10000000));
  cmd->add_option("--vary", a->vary, "what varies: push, friction, payload, terrain_seed, noise (the sensor-noise seed alone: every variant has its own), all, "
                  "operator (random operator commands, terrain and pushes inside the robot's envelope: docs/reliability.md; "
                  "with noise and payload only), or a comma list")
      ->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "parallel runs (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", a->out_dir, "write DIR/runs.csv, DIR/sweep.json and DIR/runs/<index>/ (summary, log)");
  cmd->add_option("--shard", a->shard, "run slice i of N (1 <= i <= N) of the sweep, e.g. for a job array");
  cmd->add_option("--seed", a->seed, "base seed of the variants (default: the scenario's)")->check(kNonNegative);
  cmd->add_option("--set", a->sets, "override a scenario field for every run: KEY=VALUE (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--push-window-s", a->push_window_s, "push time range FROM TO (default: settled gait to 1.5 s "
                                                       "before the end)")->expected(2);
  cmd->add_option("--push-speed-mps", a->push_speed_mps, "largest push: the impulse that gives the robot this speed")
      ->capture_default_str()->check(kNonNegative);
  cmd->add_option("--payload-max-kg", a->payload_max_kg,
                  "largest payload of --vary payload, uniform from 0 (10 kg is 21% of Cheetah 3; give 20% of another "
                  "robot's mass)")
      ->capture_default_str()->check(kNonNegative);
  cmd->add_option("--operator-terrain", a->operator_terrain,
                  "with --vary operator: draw only these terrain classes, comma-separated (flat, low_friction, slope, "
                  "rough, debris; default all, flat twice as often); a run's other draws stay as they were");
  cmd->add_option("--index", a->index, "run only variant K, with a full log (reproduces one run of the sweep)")
      ->check(kNonNegative);
  cmd->add_option("--worst", a->worst, "worst cases to print")->capture_default_str()->check(CLI::Range(0, 1000));
  cmd->add_option("--min-survival", a->min_survival, "exit 1 when the survival rate is below this fraction")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--merge", a->merge, "join the slices in these --out folders (with --out: write the merged runs.csv; "
                                       "a --merge folder that is the --out folder itself is skipped when it holds an earlier merge)")
      ->expected(1, 100000);
  cmd->add_flag("--gather-runs", a->gather_runs, "with --merge and --out: also copy every run's DIR/runs/<index>/ "
                                                 "(summary.json, log.csv) into the --out folder");
  cmd->footer("Survival: completed, no fall, no divergence, no safe mode. Exit status: 0 done (and survival >= "
              "--min-survival), 1 survival too low, runs missing or failed with an error, 2 bad input.");
  cmd->callback([a, exit_code] { *exit_code = sweep_main(*a); });
}

}  // namespace

static const bool kRegistered = register_command(&add_sweep);

}  // namespace cmpc::app
