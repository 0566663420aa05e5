#pragma once
// Figures of a run (tools/plot.py, Debian's python3-matplotlib), shared by `cmpc plot DIR` and
// `cmpc run ... --plots`, and the rendering options `cmpc run` shares with them (add_run_viz_options).
#include <optional>
#include <string>

#include "cmpc/scenario/video_recorder.hpp"

namespace CLI {
class App;
}

namespace cmpc::app {

struct PlotOptions {
  std::string out_dir;                  ///< empty: DIR/plots
  std::string format = "png";           ///< png, pdf or svg
  std::optional<double> torque_limit_Nm, speed_limit_radps;  ///< empty: summary.json, else the robot file
  bool quiet = false;                   ///< do not list the files written
};

/// Writes DIR/plots/*.<format> from DIR/log.csv (+ summary.json). Returns the exit code: 0 written,
/// 2 missing or malformed log (message on stderr), 1 the plotter failed (e.g. no matplotlib).
int write_plots(const std::string& run_dir, const PlotOptions& options);

/// What `cmpc run` (and `cmpc suite`) take for their figures and video besides --plots/--video.
struct RunVizOptions {
  std::string plot_format = "png";  ///< --format png|pdf|svg (with --plots)
  bool no_overlay = false;          ///< --no-overlay (with --video): no status text
};

/// Adds --format and --no-overlay to a `cmpc run`-like command, filling `options` when parsed.
void add_run_viz_options(CLI::App* command, RunVizOptions& options);

/// Copies RunVizOptions into the plot and video options of one run.
inline void apply(const RunVizOptions& viz, PlotOptions& plots) { plots.format = viz.plot_format; }
inline void apply(const RunVizOptions& viz, scenario::VideoOptions& video) { video.overlay = !viz.no_overlay; }

}  // namespace cmpc::app
