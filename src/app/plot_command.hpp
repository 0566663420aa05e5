#pragma once
// Figures of a run (tools/plot.py, Debian's python3-matplotlib), shared by `cmpc plot DIR` and
// `cmpc run ... --plots`.
#include <optional>
#include <string>

namespace cmpc::app {

struct PlotOptions {
  std::string out_dir;                  ///< empty: DIR/plots
  std::optional<double> torque_limit_Nm, speed_limit_radps;  ///< empty: summary.json, else the robot file
  bool quiet = false;                   ///< do not list the files written
};

/// Writes DIR/plots/*.png from DIR/log.csv (+ summary.json). Returns the exit code: 0 written,
/// 2 missing or malformed log (message on stderr), 1 the plotter failed (e.g. no matplotlib).
int write_plots(const std::string& run_dir, const PlotOptions& options);

}  // namespace cmpc::app
