// `cmpc qp solve IN [--out OUT] [--solver least_distance|active_set|ipm] [--max-iterations N]`
// (docs/outputs.md, "The QP text file"): reads a QP dump, solves it with one of the project's solvers,
// prints status, objective, iterations, active constraints, solve time and KKT residuals, and
// writes OUT (same format, U set to the solution) when the solve is optimal.
// Exit codes: 0 optimal, 1 infeasible / not solved / OUT not writable, 2 malformed IN.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "app/command_registry.hpp"
#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/mpc/mpc_params.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"
#include "cmpc/qp/qp_io.hpp"

namespace cmpc::app {
namespace {

struct QpSolveOptions {
  std::string in_path;
  std::string out_path;
  std::string solver = "least_distance";  // the MPC's default (config mpc.solver)
  int max_iterations = 0;  // 0: the solver's default
};

// Solves with the chosen method, timing solve() only (construction preallocates).
QpInfo solve_problem(const QpSolveOptions& options, const QpProblem& qp, Eigen::VectorXd* U) {
  QpSettings settings;
  if (options.max_iterations > 0) settings.max_iterations = settings.ipm_max_iterations = options.max_iterations;
  U->resize(qp.n());
  QpSolverKind kind = QpSolverKind::kLeastDistance;
  parse_qp_solver_name(options.solver, &kind);  // checked by CLI11
  const auto timed = [](auto&& solve) {
    const auto t0 = std::chrono::steady_clock::now();
    QpInfo info = solve();
    info.solve_time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return info;
  };
  switch (kind) {
    case QpSolverKind::kInteriorPoint: {
      InteriorPointSolver solver(qp.n(), qp.m(), settings);
      return timed([&] { return solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, *U); });
    }
    case QpSolverKind::kDualActiveSet: {
      DualActiveSetSolver solver(qp.n(), qp.m(), settings);
      return timed([&] { return solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, *U); });
    }
    case QpSolverKind::kLeastDistance:
      break;
  }
  LeastDistanceSolver solver(qp.n(), qp.m(), settings);
  Eigen::VectorXd lambda(qp.m());
  return timed([&] { return solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, *U, lambda); });
}

void print_info(const QpSolveOptions& options, const QpProblem& qp, const QpInfo& info) {
  std::printf("file: %s (n %d, m %d)\n", options.in_path.c_str(), qp.n(), qp.m());
  std::printf("solver: %s\n", options.solver.c_str());
  std::printf("status: %s\n", qp_status_name(info.status));
  std::printf("objective: %.17g\n", info.objective);
  std::printf("iterations: %d\n", info.iterations);
  std::printf("active constraints: %d\n", info.active_constraints);
  std::printf("solve time: %.1f us\n", info.solve_time_us);
  std::printf("stationarity: %.3e\n", info.stationarity);
  std::printf("primal infeasibility: %.3e\n", info.primal_infeasibility);
  std::printf("dual infeasibility: %.3e\n", info.dual_infeasibility);
  std::printf("complementarity: %.3e\n", info.complementarity);
}

int run_qp_solve(const QpSolveOptions& options) {
  QpProblem qp;
  try {
    qp = read_qp(options.in_path);
  } catch (const QpOpenError& e) {
    std::fprintf(stderr, "cmpc qp solve: %s\n", e.what());
    return kExitBadInput;
  } catch (const QpFormatError& e) {
    std::fprintf(stderr, "cmpc qp solve: malformed QP file: %s\n", e.what());
    return kExitBadInput;
  }
  Eigen::VectorXd U;
  const QpInfo info = solve_problem(options, qp, &U);
  print_info(options, qp, info);
  if (info.status == QpStatus::kInvalidInput) {
    std::fprintf(stderr, "cmpc qp solve: %s: the solver rejected the data\n", options.in_path.c_str());
    return kExitBadInput;
  }
  if (info.status != QpStatus::kOptimal) {
    if (!options.out_path.empty()) std::printf("not written: %s (no optimal solution)\n", options.out_path.c_str());
    return kExitFailed;
  }
  if (!options.out_path.empty()) {
    try {
      write_qp(options.out_path, qp, &U);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cmpc qp solve: %s\n", e.what());
      return kExitFailed;
    }
    std::printf("written: %s\n", options.out_path.c_str());
  }
  return kExitOk;
}

void add_qp_solve_command(CLI::App& app, int* exit_code) {
  CLI::App* group = subcommand_group(app, "qp", "Condensed QP tools (dump, solve)");
  auto options = std::make_shared<QpSolveOptions>();
  CLI::App* cmd = group->add_subcommand(
      "solve", "Solve a QP dump file; exit 0 optimal, 1 infeasible or not solved, 2 malformed file");
  cmd->add_option("IN", options->in_path, "QP text file (the format of `cmpc qp dump`, docs/outputs.md; its U block is ignored)")->required();
  cmd->add_option("--out", options->out_path, "write the QP with U set to the solution (only when optimal)");
  cmd->add_option("--solver", options->solver,
                  "least_distance (dual active set in least-distance form, the MPC's default), active_set "
                  "(Goldfarb-Idnani) or ipm (interior point)")
      ->capture_default_str()
      ->check(CLI::IsMember({"least_distance", "active_set", "ipm"}));
  cmd->add_option("--max-iterations", options->max_iterations, "iteration cap (default: the solver's)")
      ->check(kPositive);
  cmd->callback([options, exit_code] { *exit_code = run_qp_solve(*options); });
}

const bool kRegistered = register_command(&add_qp_solve_command);

}  // namespace
}  // namespace cmpc::app
