// `cmpc run SCENARIO.yaml` and `cmpc suite [DIR]` (docs/scenarios.md): headless runs
// of scenario files through the scenario runner (src/cmpc/scenario/runner.hpp).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/command_registry.hpp"
#include "app/plot_command.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/scenario/run_outputs.hpp"
#include "cmpc/scenario/runner.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/scenario/video_recorder.hpp"
#include "cmpc/sim/mujoco_model.hpp"

namespace cmpc::app {

namespace {

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  std::string out_root = "out";   ///< without --out: out_root/<scenario name>
  long long seed = -1;
  std::vector<std::string> sets;
  double log_hz = 1000.0;
  bool timing_in_log = false;
  bool deterministic = false;     ///< accepted for old scripts: log.csv is deterministic anyway
  bool plots = false;             ///< --plots: DIR/plots/*.png after the run
  RunVizOptions viz;              ///< --format, --no-overlay
  std::string video;              ///< --video FILE.mp4
  int video_width = 640, video_height = 480;
};

/// "WxH" -> width, height (even, 16..4096); false when malformed.
bool parse_size(const std::string& s, int& w, int& h) {
  char x = 0, extra = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra)) return false;
  return w >= 16 && h >= 16 && w <= 4096 && h <= 4096 && w % 2 == 0 && h % 2 == 0;
}

/// Runs one scenario file; returns the exit code (0 passed, 1 failed, 2 bad input).
int run_one(const RunArgs& a, bool print, scenario::RunMetrics* result_out = nullptr) {
  try {
    const scenario::Scenario sc = scenario::load_scenario(a.scenario, a.sets);
    scenario::RunOptions opt;
    if (a.seed >= 0) opt.seed = static_cast<std::uint64_t>(a.seed);
    opt.log_hz = a.log_hz;
    opt.timing_in_log = a.timing_in_log;
    std::unique_ptr<scenario::VideoRecorder> video;
    if (!a.video.empty()) {
      scenario::VideoOptions vo{a.video, a.video_width, a.video_height, 30, sc.duration_s, print};
      apply(a.viz, vo);
      video = std::make_unique<scenario::VideoRecorder>(vo);
      opt.on_tick = video->hook();
    }
    scenario::RunResult r = scenario::run_scenario(sc, opt);
    if (video) video->finish();
    const std::string out_dir = a.out_dir.empty() ? a.out_root + "/" + sc.name : a.out_dir;
    scenario::write_run_outputs(r, out_dir);
    if (print) std::cout << scenario::format_human_summary(r.metrics, out_dir) << std::flush;
    if (video && print)
      std::cout << "  video: " << a.video << " (" << video->frames() << " frames at 30 fps, " << a.video_width << "x"
                << a.video_height << ", rendered at " << std::fixed << std::setprecision(1) << video->render_fps()
                << " fps)\n";
    const bool passed = r.metrics.passed;
    if (result_out) *result_out = std::move(r.metrics);
    if (a.plots) {
      PlotOptions po;
      po.quiet = true;
      apply(a.viz, po);
      const int rc = write_plots(out_dir, po);
      if (rc != kExitOk) {
        std::cerr << "cmpc: the plots of " << out_dir << " failed (see above)\n";
        return kExitFailed;
      }
    }
    return passed ? kExitOk : kExitFailed;
  } catch (const YamlError& e) {
    std::cerr << "cmpc: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const sim::RenderError& e) {
    std::cerr << "cmpc: --video " << a.video << ": " << e.what() << "\n";
    return kExitFailed;
  } catch (const sim::MujocoError& e) {
    std::cerr << "cmpc: " << a.scenario << ": " << e.what() << "\n";
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "cmpc: " << a.scenario << ": error: " << e.what() << "\n";
    return kExitFailed;
  }
}

void add_run(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run one scenario headless; writes DIR/log.csv and DIR/summary.json");
  run->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
  run->add_option("--out", args->out_dir, "output folder (default out/<name>)");
  run->add_option("--seed", args->seed, "override the scenario's seed")->check(kNonNegative);
  run->add_option("--set", args->sets, "override a scenario field: KEY=VALUE (e.g. duration_s=3, "
                                       "commands[1].vx_mps=0.5); repeatable")->allow_extra_args(false);
  run->add_option("--log-hz", args->log_hz, "log.csv rows per second (default 1000: every tick)")
      ->check(CLI::Range(0.001, 1000.0));
  run->add_flag("--timing-in-log", args->timing_in_log,
                "also write the wall-clock MPC update times into log.csv's mpc_solve_us column (log.csv then "
                "differs between runs; by default that column is 0 and the times are in DIR/mpc_times.csv)");
  run->add_flag("--deterministic", args->deterministic, "(the default; accepted for old scripts)")->group("");
  run->add_flag("--plots", args->plots, "write PNG figures of the run to DIR/plots/ (as `cmpc plot DIR`)");
  add_run_viz_options(run, args->viz);
  run->add_option("--video", args->video, "render a video (30 fps, camera following the trunk) to FILE.mp4; "
                                          "off-screen (EGL or OSMesa), needs ffmpeg");
  auto size = std::make_shared<std::string>("640x480");
  run->add_option("--video-size", *size, "video frame size WxH, even numbers (default 640x480)");
  run->footer("Exit status: 0 every expectation held, 1 an expectation failed (or the video or plots failed), "
              "2 bad input.");
  run->callback([args, size, exit_code] {
    if (!parse_size(*size, args->video_width, args->video_height)) {
      std::cerr << "cmpc: bad input: --video-size " << *size << ": expected WxH, even numbers from 16 to 4096 "
                << "(e.g. 640x480)\n";
      *exit_code = kExitBadInput;
      return;
    }
    *exit_code = run_one(*args, true);
  });
}

std::string pad(const std::string& s, std::size_t n) { return s.size() >= n ? s : s + std::string(n - s.size(), ' '); }

// One markdown row of the results table from a run's summary.json: the figures a locomotion
// paper reports (peak and window-mean speeds, worst roll and pitch, MPC solve time, estimator
// errors). "-" where the run has no such figure (no window, ground-truth estimator).
std::string markdown_row(const std::string& stem, const char* result, const nlohmann::ordered_json& s) {
  const auto num = [](const nlohmann::ordered_json& j, const char* key, const char* format) -> std::string {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, format, j[key].get<double>());
    return buf;
  };
  const nlohmann::ordered_json none = nlohmann::ordered_json::object();
  const nlohmann::ordered_json& peak = s.contains("peak") ? s["peak"] : none;
  const nlohmann::ordered_json& window =
      s.contains("windows") && s["windows"].is_array() && !s["windows"].empty() ? s["windows"].back() : none;
  const nlohmann::ordered_json& solve = s.contains("mpc") && s["mpc"].contains("solve_us") ? s["mpc"]["solve_us"] : none;
  const nlohmann::ordered_json& est =
      s.contains("estimator") && s["estimator"].value("kind", "") == "kalman" ? s["estimator"] : none;
  std::string window_span = "-";
  if (window.contains("from_s")) window_span = num(window, "from_s", "%g") + "-" + num(window, "to_s", "%g") + " s";
  std::ostringstream row;
  row << "| " << stem << " | " << result << " | " << num(peak, "vx_mps", "%.2f") << " | " << num(peak, "vy_mps", "%.2f")
      << " | " << num(peak, "yaw_rate_dps", "%.0f") << " | " << window_span << ": " << num(window, "vx_mps", "%.2f") << " / "
      << num(window, "vy_mps", "%.2f") << " / " << num(window, "yaw_rate_dps", "%.0f") << " | "
      << num(s, "max_abs_roll_deg", "%.1f") << " | " << num(s, "max_abs_pitch_deg", "%.1f") << " | "
      << num(solve, "median", "%.0f") << " / " << num(solve, "p99", "%.0f") << " | "
      << num(est, "velocity_rms_error_mps", "%.3f") << " | " << num(est, "height_rms_error_m", "%.3f") << " |\n";
  return row.str();
}

constexpr const char* kMarkdownHeader =
    "| scenario | result | peak vx m/s | peak vy m/s | peak yaw rate deg/s | window: mean vx / vy m/s / yaw rate deg/s "
    "| max abs roll deg | max abs pitch deg | MPC solve us median / p99 | est. velocity RMS m/s | est. height RMS m |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|\n";

struct SuiteArgs {
  std::string dir = "scenarios";
  std::string markdown;
  std::string out_root = "out";  ///< each scenario's outputs go to OUT/<name>/
  bool plots = false;
  RunVizOptions viz;             ///< --format for the plots
  std::vector<std::string> sets;  ///< --set KEY=VALUE, applied to every scenario
  int jobs = 1;                   ///< --jobs: scenarios run at once
};

/// A run's exit code as the suite's result column.
const char* result_word(int rc) { return rc == kExitOk ? "passed" : rc == kExitBadInput ? "BAD INPUT" : "FAILED"; }

int run_suite(const SuiteArgs& args) {
  const std::string& dir = args.dir;
  const std::string& markdown_path = args.markdown;
  namespace fs = std::filesystem;
  std::error_code ec;  // non-throwing forms: an unreadable or too long name is bad input, not a crash
  if (!fs::is_directory(dir, ec)) {
    std::cerr << "cmpc: bad input: " << dir << ": no such folder\n";
    return kExitBadInput;
  }
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == ".yaml") files.push_back(it->path().string());
  if (ec) {
    std::cerr << "cmpc: bad input: " << dir << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << "cmpc: bad input: " << dir << ": no *.yaml scenario files\n";
    return kExitBadInput;
  }
  std::ostringstream table, markdown;
  markdown << kMarkdownHeader;
  table << pad("scenario", 28) << pad("result", 10) << pad("fell", 6) << pad("sim s", 8) << pad("wall s", 8)
        << pad("RTF", 7) << "failed checks\n";
  // the runs, in order of the sorted files; with --jobs several at once (each run is independent:
  // its own MuJoCo model and data, its own output folder), the table in file order all the same
  struct SuiteRow {
    int rc = kExitFailed;
    scenario::RunMetrics metrics;
  };
  std::vector<SuiteRow> rows(files.size());
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  const bool parallel = args.jobs > 1 && files.size() > 1;
  auto worker = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      const std::string stem = fs::path(files[i]).stem().string();
      if (!parallel) std::cout << "[" << i + 1 << "/" << files.size() << "] " << stem << " ..." << std::flush;
      RunArgs a;
      a.scenario = files[i];
      a.out_root = args.out_root;
      a.plots = args.plots;
      a.viz = args.viz;
      a.sets = args.sets;
      rows[i].rc = run_one(a, false, &rows[i].metrics);
      std::lock_guard<std::mutex> lock(print_mutex);
      if (parallel) std::cout << "[" << i + 1 << "/" << files.size() << "] " << stem << " ...";
      std::cout << " " << result_word(rows[i].rc) << "\n" << std::flush;
    }
  };
  std::vector<std::thread> threads;
  if (parallel)
    for (int j = 1; j < std::min<int>(args.jobs, static_cast<int>(files.size())); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  int failures = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string stem = fs::path(files[i]).stem().string();
    const int rc = rows[i].rc;
    const scenario::RunMetrics& r = rows[i].metrics;
    std::string failed;
    for (const auto& c : r.checks) {
      if (c.passed) continue;
      if (!failed.empty()) failed += ", ";
      failed += c.name;
    }
    if (rc == kExitBadInput) failed = "bad input (see above)";
    if (r.diverged) failed = failed.empty() ? std::string("diverged") : "diverged, " + failed;
    const char* result = result_word(rc);
    failures += rc != kExitOk;
    char nums[96];
    std::snprintf(nums, sizeof nums, "%-8.2f%-8.2f%-7.1f", r.sim_time_s, r.wall_time_s, r.realtime_factor);
    table << pad(stem, 28) << pad(result, 10) << pad(rc == kExitBadInput ? "-" : (r.fell ? "yes" : "no"), 6) << nums
          << failed << "\n";
    markdown << markdown_row(stem, result, scenario::summary_json(r));
  }
  if (!markdown_path.empty()) {
    std::ofstream f(markdown_path);
    f << markdown.str();
    if (!f) {
      std::cerr << "cmpc: cannot write " << markdown_path << "\n";
      return kExitFailed;
    }
  }
  std::cout << "\n" << table.str() << "\n"
            << files.size() - failures << " of " << files.size() << " scenarios passed\n";
  return failures == 0 ? kExitOk : kExitFailed;
}

void add_suite(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* suite = app.add_subcommand("suite", "Run every scenario file of a folder and print a table");
  suite->add_option("dir", args->dir, "folder of scenario files (default scenarios/)");
  suite->add_option("--markdown", args->markdown,
                    "also write a markdown table of the results (peak and mean speeds, max roll and pitch, MPC "
                    "solve median / p99, estimator errors)");
  suite->add_option("--out", args->out_root, "outputs go to DIR/<name>/, name the scenario's `name` (default out)");
  suite->add_option("--set", args->sets,
                    "override a field of every scenario: KEY=VALUE, as `cmpc run --set` (repeatable; e.g. "
                    "estimator=ground_truth, controller_overrides.mpc.weights.theta=[2,2,1]): a change tried "
                    "on the whole suite")->allow_extra_args(false);
  suite->add_option("--jobs", args->jobs,
                    "run this many scenarios at once (default 1); the table and the outputs are the same, "
                    "the progress lines come as runs finish (scenarios must have distinct names: each "
                    "writes OUT/<name>/)")
      ->check(CLI::Range(1, 1024));
  suite->add_flag("--plots", args->plots, "also write each run's figures to DIR/<name>/plots/");
  suite->add_option("--format", args->viz.plot_format, "file format of the --plots figures: png (default), pdf or svg")
      ->check(CLI::IsMember({"png", "pdf", "svg"}));
  suite->footer("Outputs go to out/<name>/ (or --out DIR/<name>/). Exit status: 0 all passed, 1 any "
                "failed, 2 no such folder.");
  suite->callback([args, exit_code] { *exit_code = run_suite(*args); });
}

void add_run_commands(CLI::App& app, int* exit_code) {
  add_run(app, exit_code);
  add_suite(app, exit_code);
}

}  // namespace

static const bool kRegistered = register_command(&add_run_commands);

}  // namespace cmpc::app
