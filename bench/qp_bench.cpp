// Timings of the QP solvers (Google Benchmark): dense random problems with a controlled
// number of active rows, and a Cheetah-like condensed force QP (friction-pyramid rows).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"

namespace {

struct BenchQp {
  Eigen::MatrixXd H, C;
  Eigen::VectorXd g, lb, ub;
};

// Dense random QP: rows two-sided around a feasible point; `pull` sets how far the unconstrained
// minimiser lies outside, hence how many rows are active.
BenchQp dense_qp(int n, int m, double pull, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  BenchQp qp;
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  qp.H = A * A.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.C = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return normal(rng); });
  const Eigen::VectorXd far = Eigen::VectorXd::NullaryExpr(n, [&] { return pull * normal(rng); });
  qp.g = -qp.H * far;
  qp.lb = Eigen::VectorXd::Constant(m, -1.0 * std::sqrt(n));
  qp.ub = Eigen::VectorXd::Constant(m, 1.0 * std::sqrt(n));
  return qp;
}

// Condensed-MPC-like force QP: H = B'B + alpha I with a dense lower block-triangular B,
// per foot-stage 5 friction-pyramid rows (mu = 0.6, fz in [10, 150] N) on 3 forces.
BenchQp force_qp(int feet_stages, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 3 * feet_stages, m = 5 * feet_stages;
  BenchQp qp;
  Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 0.05 * normal(rng); });
  B = B.triangularView<Eigen::Lower>();
  qp.H = B.transpose() * B + 4e-2 * Eigen::MatrixXd::Identity(n, n);
  qp.g = Eigen::VectorXd::NullaryExpr(n, [&] { return 20.0 * normal(rng); });
  qp.C = Eigen::MatrixXd::Zero(m, n);
  qp.lb = Eigen::VectorXd::Constant(m, -std::numeric_limits<double>::infinity());
  qp.ub = Eigen::VectorXd::Zero(m);
  const double mu = 0.6;
  for (int f = 0; f < feet_stages; ++f) {
    const int v = 3 * f, r = 5 * f;
    qp.C(r, v) = 1;      qp.C(r, v + 2) = -mu;
    qp.C(r + 1, v) = -1; qp.C(r + 1, v + 2) = -mu;
    qp.C(r + 2, v + 1) = 1;  qp.C(r + 2, v + 2) = -mu;
    qp.C(r + 3, v + 1) = -1; qp.C(r + 3, v + 2) = -mu;
    qp.C(r + 4, v + 2) = 1;
    qp.lb[r + 4] = 10.0;
    qp.ub[r + 4] = 150.0;
  }
  return qp;
}

template <class Solver>
void run(benchmark::State& state, const BenchQp& qp, bool warm) {
  const int n = static_cast<int>(qp.H.rows()), m = static_cast<int>(qp.C.rows());
  Solver solver(n, m);
  Eigen::VectorXd U(n);
  cmpc::QpInfo info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U);
  std::vector<std::int8_t> ws(solver.working_set().begin(), solver.working_set().end());
  for (auto _ : state) {
    if constexpr (std::is_same_v<Solver, cmpc::DualActiveSetSolver>) {
      info = warm ? solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, ws) : solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U);
    } else {
      info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U);
    }
    benchmark::DoNotOptimize(U.data());
  }
  state.counters["active"] = info.active_constraints;
  state.counters["iterations"] = info.iterations;
  state.counters["optimal"] = info.status == cmpc::QpStatus::kOptimal;
}

void BM_ActiveSetDense60x120(benchmark::State& s) { run<cmpc::DualActiveSetSolver>(s, dense_qp(60, 120, 1.6, 1), false); }
void BM_ActiveSetDense120x240(benchmark::State& s) { run<cmpc::DualActiveSetSolver>(s, dense_qp(120, 240, 2.4, 2), false); }
void BM_ActiveSetDense120x240Warm(benchmark::State& s) { run<cmpc::DualActiveSetSolver>(s, dense_qp(120, 240, 2.4, 2), true); }
void BM_ActiveSetDense200x400(benchmark::State& s) { run<cmpc::DualActiveSetSolver>(s, dense_qp(200, 400, 2.4, 3), false); }
void BM_ActiveSetForce120x200(benchmark::State& s) { run<cmpc::DualActiveSetSolver>(s, force_qp(40, 4), false); }
void BM_ActiveSetForce120x200Warm(benchmark::State& s) { run<cmpc::DualActiveSetSolver>(s, force_qp(40, 4), true); }
void BM_InteriorPointDense60x120(benchmark::State& s) { run<cmpc::InteriorPointSolver>(s, dense_qp(60, 120, 1.6, 1), false); }
void BM_InteriorPointDense120x240(benchmark::State& s) { run<cmpc::InteriorPointSolver>(s, dense_qp(120, 240, 2.4, 2), false); }

// the brief's targets: 60 x 120 with ~10 active rows, 120 x 240 with ~40; pull 0 = setup only
void BM_ActiveSetDenseSized(benchmark::State& s) {
  run<cmpc::DualActiveSetSolver>(s, dense_qp(static_cast<int>(s.range(0)), 2 * static_cast<int>(s.range(0)),
                                             s.range(1) / 100.0, 5), false);
}
BENCHMARK(BM_ActiveSetDenseSized)->Args({60, 0})->Args({60, 110})->Args({120, 0})->Args({120, 155})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetDense60x120)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetDense120x240)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetDense120x240Warm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetDense200x400)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetForce120x200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetForce120x200Warm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InteriorPointDense60x120)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InteriorPointDense120x240)->Unit(benchmark::kMicrosecond);

}  // namespace
