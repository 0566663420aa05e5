#pragma once
// Runs one scenario headless on a Session (session.hpp): steps it with the scenario's command
// schedule for duration_s, measures the run on the true state (run_metrics.hpp), buffers log.csv
// in memory and evaluates `expect`. No file is written here: write_run_outputs does that.
//
// A run stops 0.5 s after a fall (the session's fall test), or at a divergence.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "cmpc/scenario/log_buffer.hpp"
#include "cmpc/scenario/run_metrics.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

class Session;

/// Called after every tick that advanced the physics, outside the controller tick (e.g. to render
/// a video frame of the session's simulation); session.last_tick() is the tick just run.
using TickHook = std::function<void(Session& session)>;

struct RunOptions {
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's
  double log_hz = 1000.0;             ///< log.csv rows per second (<= 1000)
  bool record_log = true;             ///< false: no log.csv buffer (a sweep run that writes nothing)
  bool timing_in_log = false;         ///< also keep wall-clock MPC times in log.csv (then it differs run to run)
  TickHook on_tick;                   ///< optional
};

/// The run: its metrics and its log.csv, in memory.
struct RunResult {
  RunMetrics metrics;
  LogBuffer log;
};

/// Runs the scenario. Throws YamlError / ControllerConfigError for bad input found late (e.g. a
/// controller override), sim::MujocoError when the world cannot be built.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace cmpc::scenario
