#pragma once
// A run's files (docs/outputs.md): DIR/summary.json (the metrics, rounded), DIR/log.csv (the
// buffered log) and DIR/mpc_times.csv (the wall-clock time of every MPC update, apart from
// log.csv so that the log stays byte-identical from run to run), and the human summary that
// `cmpc run` prints.
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "cmpc/scenario/runner.hpp"

namespace cmpc::scenario {

/// A file or folder of a run's outputs could not be written; what() names it.
class RunOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// x rounded to 1/scale (summary.json's precision); NaN and infinity give null.
nlohmann::json rounded(double x, double scale = 1e4);

/// What summary.json holds.
nlohmann::ordered_json summary_json(const RunMetrics& metrics);

/// Creates `dir` and writes log.csv, mpc_times.csv and summary.json into it; throws
/// RunOutputError naming the folder or file that could not be written.
void write_run_outputs(const RunResult& run, const std::string& dir);

/// The human summary printed by `cmpc run` (`dir`: where the outputs went).
std::string format_human_summary(const RunMetrics& metrics, const std::string& dir);

}  // namespace cmpc::scenario
