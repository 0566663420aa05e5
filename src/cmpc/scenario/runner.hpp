#pragma once
// Runs one scenario headless: builds the simulated robot and terrain, the controller (through
// make_controller), steps the 1 kHz loop (sensors -> controller -> motor model -> MuJoCo), detects
// falls, evaluates `expect` on the true state and writes DIR/log.csv and DIR/summary.json.
//
// A fall (DESIGN.md): trunk COM height above the terrain under it below 40% of the nominal height,
// |roll| or |pitch| over 60 deg, or the trunk touching the terrain. Detection is armed once the
// start-up controller has finished (telemetry.standing_up false) for `initial: lying`, from the
// start for `initial: standing`. A run stops 0.5 s after a fall, or at a divergence.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cmpc/scenario/scenario.hpp"

namespace cmpc::sim {
class Simulation;
}

namespace cmpc::scenario {

/// What the run loop shows a per-tick hook: the state at t_s (before the step) and what the
/// controller made of it.
struct TickView {
  double t_s = 0.0;
  const OperatorCommand* command = nullptr;
  const BodyState* truth = nullptr;
  const ControllerTelemetry* telemetry = nullptr;
};

/// Called once per controller tick, outside Controller::tick (e.g. to render a video frame).
using TickHook = std::function<void(sim::Simulation& sim, const TickView& view)>;

struct RunOptions {
  std::string out_dir;                ///< empty: out/<name>
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's
  double log_hz = 1000.0;             ///< log rows per second (<= 1000)
  bool timing_in_log = false;         ///< also write wall-clock MPC times in log.csv (then it differs run to run)
  TickHook on_tick;                   ///< optional; called every tick before the simulation step
};

struct CheckResult {
  std::string name;
  bool passed = false;
  nlohmann::json value;     ///< what was measured
  std::string expected;     ///< e.g. "<= 10", "in [0.9, 1.1]"
};

struct RunResult {
  bool completed = false;   ///< reached duration_s (no divergence, no early stop after a fall)
  bool fell = false;
  bool diverged = false;
  double fall_time_s = 0.0;
  std::string fall_reason;
  double sim_time_s = 0.0, wall_time_s = 0.0, realtime_factor = 0.0;
  std::vector<CheckResult> checks;
  bool passed = false;      ///< completed (or fell and no_fall not required) and every check held
  nlohmann::ordered_json summary;   ///< what summary.json holds
  std::string out_dir;
};

/// Runs the scenario. Throws YamlError / ControllerConfigError for bad input found late (e.g. a
/// controller override), std::runtime_error for I/O failures.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

/// Why the robot counts as fallen, or "" when it has not: trunk lower than 0.4 x the nominal
/// height above the terrain, |roll| or |pitch| over 60 deg, or the trunk touching the terrain.
std::string fall_reason(const BodyState& body, double height_above_terrain_m, bool trunk_contact,
                        double nominal_height_m);

/// The human summary printed by `cmpc run`.
std::string format_human_summary(const Scenario& scenario, const RunResult& result);

}  // namespace cmpc::scenario
