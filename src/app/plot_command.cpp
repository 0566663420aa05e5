// `cmpc plot DIR`: the figures of an existing run (and the plotting step of `cmpc run --plots`).
// The figures are drawn by tools/plot.py with Debian's /usr/bin/python3 (python3-matplotlib);
// CMPC_PYTHON names another interpreter.
#include "app/plot_command.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "app/command_registry.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/sim/render.hpp"

extern char** environ;

namespace cmpc::app {

namespace {

std::string python_interpreter() {
  if (const char* p = std::getenv("CMPC_PYTHON"); p && *p) return p;
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";  // Debian's, with matplotlib
  return sim::find_on_path("python3");
}

/// Runs argv[0] (a path) with our stdout/stderr; its exit status, or -1 when it could not start.
int run_program(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace

int write_plots(const std::string& dir, const PlotOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;  // non-throwing forms: a name too long for the file system is bad input too
  if (!fs::is_directory(dir, ec)) {
    std::cerr << "cmpc plot: bad input: " << dir << ": no such folder (a run's output folder, e.g. out/demo)\n";
    return kExitBadInput;
  }
  if (!fs::is_regular_file(fs::path(dir) / "log.csv", ec)) {
    std::cerr << "cmpc plot: bad input: " << (fs::path(dir) / "log.csv").string()
              << ": no such file (write it with `cmpc run SCENARIO --out " << dir << "`)\n";
    return kExitBadInput;
  }
  const std::string python = python_interpreter();
  const std::string script = scenario::repo_root() + "/tools/plot.py";
  if (python.empty()) {
    std::cerr << "cmpc plot: no python3 found (Debian: apt-get install python3-matplotlib)\n";
    return kExitFailed;
  }
  std::vector<std::string> args = {python, script, dir};
  if (!o.out_dir.empty()) args.insert(args.end(), {"--out", o.out_dir});
  if (o.torque_limit_Nm) args.insert(args.end(), {"--torque-limit", number(*o.torque_limit_Nm)});
  if (o.speed_limit_radps) args.insert(args.end(), {"--speed-limit", number(*o.speed_limit_radps)});
  args.insert(args.end(), {"--format", o.format.empty() ? std::string("png") : o.format});
  if (o.quiet) args.push_back("--quiet");
  const int rc = run_program(args);
  if (rc == 0) return kExitOk;
  if (rc == 2) return kExitBadInput;  // the plotter named the problem
  if (rc < 0) std::cerr << "cmpc plot: cannot run " << python << " " << script << "\n";
  return kExitFailed;
}

void add_run_viz_options(CLI::App* command, RunVizOptions& o) {
  command->add_option("--format", o.plot_format, "file format of the --plots figures: png (default), pdf or svg")
      ->check(CLI::IsMember({"png", "pdf", "svg"}));
  command->add_flag("--no-overlay", o.no_overlay, "--video without the status text in the corner");
}

namespace {

void add_plot_command(CLI::App& app, int* exit_code) {
  struct Args {
    std::string dir;
    PlotOptions options;
    double torque = 0, speed = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* plot = app.add_subcommand("plot", "Figures of a run from DIR/log.csv, DIR/summary.json, DIR/mpc_times.csv");
  plot->add_option("dir", a->dir, "a run's output folder (e.g. out/demo)")->required();
  plot->add_option("--out", a->options.out_dir, "where the figures go (default DIR/plots)");
  plot->add_option("--format", a->options.format, "file format: png (default), pdf or svg")
      ->check(CLI::IsMember({"png", "pdf", "svg"}));
  plot->add_option("--torque-limit", a->torque, "joint torque limit to draw [N m] (default: summary.json, "
                                                 "else robots/cheetah3.yaml)")->check(kPositive);
  plot->add_option("--speed-limit", a->speed, "joint speed limit to draw [rad/s] (default: summary.json, "
                                               "else robots/cheetah3.yaml)")->check(kPositive);
  plot->footer(
      "Figures (DIR/plots/, docs/visualisation.md): velocity (paper Fig. 10), orientation (Figs. 6, 7),\n"
      "height (trunk and terrain), estimation_error (estimate - truth), forces (Fig. 9), joints (Fig. 8),\n"
      "yaw_rate (Fig. 5), mpc_solve_times (Fig. 4), path; e.g. velocity.png. Pushes are marked on each.\n"
      "Drawn by tools/plot.py with /usr/bin/python3 (Debian's python3-matplotlib; CMPC_PYTHON overrides).\n"
      "Exit status: 0 written, 1 the plotter failed, 2 missing or malformed log.");
  plot->callback([a, exit_code] {
    if (a->torque > 0) a->options.torque_limit_Nm = a->torque;
    if (a->speed > 0) a->options.speed_limit_radps = a->speed;
    *exit_code = write_plots(a->dir, a->options);
  });
}

}  // namespace

static const bool kRegistered = register_command(&add_plot_command);

}  // namespace cmpc::app
