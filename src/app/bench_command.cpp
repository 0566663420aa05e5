// `cmpc bench`: MPC update timing (build + solve) on the canonical cases of bench/cases.
//
// Each case is timed in both QP forms (`--structure both`, the default): the condensed H and the
// stage-wise Riccati factor (mpc.structure, src/cmpc/mpc/stagewise_factor.hpp); a row says which
// of the two the `auto` rule picks for the case (`*`), and the stage-wise row how far its optimum
// is from the condensed one (`diff`: max |U_stagewise - U_condensed| / max(1, |U_condensed|)).
//
// Beside each case's percentiles it prints the machine's own floor: the p99 of a pure arithmetic
// loop (no memory traffic, no branches to mispredict) timed the same way and calibrated to last as
// long as the case's median update. Whatever that loop's p99 exceeds its median by is added to
// every timed section of that length by the machine (interrupts, a hypervisor taking the core),
// not by the code under test; the MPC's p99 should be read against it.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

#include "app/command_registry.hpp"
#include "app/mpc_cases.hpp"
#include "cmpc/math/percentile.hpp"

namespace cmpc::app {

namespace {

struct Percentiles {
  double median = 0, p90 = 0, p99 = 0;
};

Percentiles percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {percentile_of_sorted(v, 0.5), percentile_of_sorted(v, 0.9), percentile_of_sorted(v, 0.99)};
}

nlohmann::json to_json(const Percentiles& p) { return {{"median", p.median}, {"p90", p.p90}, {"p99", p.p99}}; }

// A dependent chain of multiply-adds: `iterations` of them take a fixed number of cycles.
double arithmetic_chain(long iterations) {
  volatile double seed = 1.0;
  double x = seed;
  for (long i = 0; i < iterations; ++i) x = x * 0.999999999 + 1e-9;
  return x;
}

double elapsed_us(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

constexpr long kCalibrationSteps = 2'000'000;

// Microseconds per step of the multiply-add chain: the fastest of a few runs, i.e. the core's
// own speed without interference. A VM's cores run faster or slower with the host's load (turbo,
// a busy hyperthread sibling); runs are comparable only at similar figures.
double chain_us_per_step() {
  double best_us = 1e300;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    volatile double sink = arithmetic_chain(kCalibrationSteps);
    (void)sink;
    best_us = std::min(best_us, elapsed_us(t0));
  }
  return best_us / kCalibrationSteps;
}

// Percentiles of `samples` timings of an arithmetic loop whose median lasts about target_us.
Percentiles machine_floor(double target_us, double us_per_step, int samples) {
  const long iterations = std::max(1L, static_cast<long>(target_us / us_per_step));
  std::vector<double> t;
  t.reserve(samples);
  for (int i = 0; i < samples; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    volatile double sink = arithmetic_chain(iterations);
    (void)sink;
    t.push_back(elapsed_us(t0));
  }
  return percentiles(t);
}

struct BenchOptions {
  std::string case_name = "all";
  int horizon = 0;
  int repeat = 2000;
  bool cold = false;
  std::string solver;  // empty: the configured one (mpc.solver)
  std::string structure = "both";  // condensed, stagewise, auto or both
  std::string json_path;
};

int run_bench(const BenchOptions& opt) {
  std::vector<std::string> names = opt.case_name == "all" ? mpc_case_names() : std::vector<std::string>{opt.case_name};
  std::vector<MpcCase> cases;  // every case loaded (and checked) before anything is printed
  for (const std::string& name : names) {
    try {
      cases.push_back(load_mpc_case(name, opt.horizon));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cmpc bench: %s\n", e.what());
      return kExitBadInput;
    }
  }
  nlohmann::json report = {{"cases", nlohmann::json::array()}};
  const double us_per_step = chain_us_per_step();
  std::printf("machine speed: %.3f ns per step of a dependent multiply-add chain (compare runs at similar figures)\n",
              1e3 * us_per_step);
  report["machine_ns_per_chain_step"] = 1e3 * us_per_step;
  std::printf("%-9s %3s %5s %5s %6s %5s %-11s | %24s | %24s | %24s | %16s | %7s\n", "case", "k", "vars", "rows",
              "active", "iter", "form (*auto)", "build us (med/p90/p99)", "solve us (med/p90/p99)",
              "total us (med/p90/p99)", "machine (med/p99)", "diff");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string& name = names[i];
    const MpcCase& c = cases[i];
    MpcParams base = c.params;
    base.warm_start = !opt.cold;
    if (!opt.solver.empty()) parse_qp_solver_name(opt.solver, &base.solver);  // checked by CLI11
    // The forms to time: both (the stage-wise one only with the least-distance solver), or one.
    std::vector<QpStructure> forms;
    if (opt.structure == "both") {
      forms.push_back(QpStructure::kCondensed);
      if (base.solver == QpSolverKind::kLeastDistance) forms.push_back(QpStructure::kStagewise);
    } else {
      QpStructure s = QpStructure::kAuto;
      parse_qp_structure_name(opt.structure, &s);  // checked by CLI11
      if (s == QpStructure::kStagewise && base.solver != QpSolverKind::kLeastDistance) {
        std::fprintf(stderr, "cmpc bench: --structure stagewise needs the least_distance solver\n");
        return kExitBadInput;
      }
      forms.push_back(s);
    }
    // The condensed optimum (one cold update) for the stage-wise rows' `diff`.
    MpcParams reference_params = base;
    reference_params.structure = QpStructure::kCondensed;
    ConvexMpc reference(reference_params);
    if (reference.update(c.input).info.status != MpcStatus::kOk) {
      std::fprintf(stderr, "cmpc bench: case %s: condensed MPC status %s\n", name.c_str(),
                   mpc_status_name(reference.last_output().info.status));
      return kExitFailed;
    }
    const int n_ref = reference.last_output().info.variables;
    const Eigen::VectorXd U_ref = reference.last_solution().head(n_ref);
    for (const QpStructure form : forms) {
      MpcParams params = base;
      params.structure = form;
      ConvexMpc mpc(params);
      std::vector<double> build, solve, total;
      MpcSolveInfo info;
      double diff = 0.0;
      // Warm start: each update is warm-started from the previous one's working set shifted by one
      // step, as in the control loop (the case does not move, so the shifted set is a prediction,
      // not the answer). Cold: every update starts empty.
      for (int r = 0; r < opt.repeat + 50; ++r) {
        const MpcOutput& out = mpc.update(c.input);
        info = out.info;
        if (info.status != MpcStatus::kOk) {
          std::fprintf(stderr, "cmpc bench: case %s: MPC status %s\n", name.c_str(), mpc_status_name(info.status));
          return kExitFailed;
        }
        if (r == 0)
          diff = (mpc.last_solution().head(n_ref) - U_ref).lpNorm<Eigen::Infinity>() /
                 std::max(1.0, U_ref.lpNorm<Eigen::Infinity>());
        if (r < 50) continue;  // warm-up
        build.push_back(info.build_us);
        solve.push_back(info.solve_us);
        total.push_back(info.total_us);
      }
      const bool stagewise = info.stagewise;
      const bool auto_pick = use_stagewise([&] { MpcParams a = base; a.structure = QpStructure::kAuto; return a; }(),
                                           info.variables) == stagewise;
      const Percentiles b = percentiles(build), s = percentiles(solve), t = percentiles(total);
      const Percentiles floor = machine_floor(t.median, us_per_step, opt.repeat);
      std::printf("%-9s %3d %5d %5d %6d %5d %-10s%c | %7.1f %7.1f %8.1f | %7.1f %7.1f %8.1f | %7.1f %7.1f %8.1f | %7.1f %8.1f"
                  " | %7.1e\n",
                  name.c_str(), params.horizon, info.variables, info.constraints, info.active_constraints,
                  info.iterations, stagewise ? "stagewise" : "condensed", auto_pick ? '*' : ' ', b.median, b.p90,
                  b.p99, s.median, s.p90, s.p99, t.median, t.p90, t.p99, floor.median, floor.p99, diff);
      report["cases"].push_back({{"name", name}, {"horizon", params.horizon}, {"variables", info.variables},
                                 {"constraints", info.constraints}, {"active", info.active_constraints},
                                 {"iterations", info.iterations}, {"warm_start", !opt.cold},
                                 {"solver", qp_solver_name(params.solver)},
                                 {"structure", stagewise ? "stagewise" : "condensed"}, {"auto_choice", auto_pick},
                                 {"difference_to_condensed", diff},
                                 {"build_us", to_json(b)},
                                 {"solve_us", to_json(s)}, {"total_us", to_json(t)},
                                 {"machine_floor_us", to_json(floor)}});
    }
  }
  if (!opt.json_path.empty()) {
    std::ofstream f(opt.json_path);
    if (!f) {
      std::fprintf(stderr, "cmpc bench: cannot write %s\n", opt.json_path.c_str());
      return kExitBadInput;
    }
    f << report.dump(2) << "\n";
  }
  return kExitOk;
}

void add_bench_command(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the MPC update (build + solve) on the canonical cases");
  cmd->add_option("--case", opt->case_name, "case name in bench/cases (" + case_names_text() + "), or all")
      ->capture_default_str();
  cmd->add_option("--horizon", opt->horizon, "override the horizon (steps)")->check(CLI::Range(1, kMaxHorizon));
  cmd->add_option("--repeat", opt->repeat, "timed updates per case")->capture_default_str()->check(CLI::Range(1, 10000000));
  cmd->add_flag("--cold", opt->cold, "start every QP cold (no warm start)");
  cmd->add_option("--solver", opt->solver, "QP solver (default: config mpc.solver)")
      ->check(CLI::IsMember({"least_distance", "active_set", "ipm"}));
  cmd->add_option("--structure", opt->structure,
                  "QP form: condensed, stagewise (least_distance only), auto (mpc.structure's rule) or both")
      ->capture_default_str()
      ->check(CLI::IsMember({"condensed", "stagewise", "auto", "both"}));
  cmd->add_option("--json", opt->json_path, "also write the results as JSON");
  cmd->callback([opt, exit_code] { *exit_code = run_bench(*opt); });
}

const bool kRegistered = register_command(&add_bench_command);

}  // namespace

}  // namespace cmpc::app
