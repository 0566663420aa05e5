// The least-distance dual active set against the previous solver (Goldfarb-Idnani with an explicit
// L^-T): the same solutions to 1e-6 on random problems, on friction-pyramid problems and on the
// MPC's own QPs (the bench cases, dumped by `cmpc qp dump`); KKT certificates; warm starts.
#include "cmpc/qp/least_distance.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/qp_io.hpp"
#include "qp_test_problems.hpp"

namespace cmpc {
namespace {

using test::TestQp;

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}

struct Pair {
  QpInfo previous, ldp;
  Eigen::VectorXd U_previous, U_ldp, lambda_ldp;
};

Pair solve_both(const TestQp& qp) {
  Pair p;
  p.U_previous.resize(qp.n());
  p.U_ldp.resize(qp.n());
  p.lambda_ldp.resize(qp.m());
  DualActiveSetSolver previous(qp.n(), qp.m());
  LeastDistanceSolver ldp(qp.n(), qp.m());
  p.previous = previous.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, p.U_previous);
  p.ldp = ldp.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, p.U_ldp, p.lambda_ldp);
  return p;
}

TEST(LeastDistance, RandomProblemsMatchThePreviousSolver) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> size(12, 200);
  int total_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = trial < 150 ? size(rng) % 80 + 12 : size(rng);
    const TestQp qp = test::random_feasible_qp(n, 2 * n, rng);
    const Pair p = solve_both(qp);
    ASSERT_EQ(p.previous.status, QpStatus::kOptimal) << trial;
    ASSERT_EQ(p.ldp.status, QpStatus::kOptimal) << "trial " << trial << " n " << n << " it " << p.ldp.iterations;
    EXPECT_LT(relative_difference(p.U_ldp, p.U_previous), 1e-6) << trial;
    const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, p.U_ldp, p.lambda_ldp, 1e-8);
    EXPECT_EQ(kkt.status, QpStatus::kOptimal) << "trial " << trial << " stat " << kkt.stationarity << " primal "
                                              << kkt.primal_infeasibility << " comp " << kkt.complementarity;
    EXPECT_NEAR(kkt.objective, p.ldp.objective, 1e-8 * std::max(1.0, std::abs(p.ldp.objective)));
    EXPECT_EQ(p.ldp.active_constraints, p.previous.active_constraints) << trial;
    total_active += p.ldp.active_constraints;
  }
  EXPECT_GT(total_active, 200 * 5);
}

// Condensed-MPC-like: H = B'B + alpha I (B lower triangular, small alpha: badly conditioned, as
// the MPC's), friction pyramids with fz bounds on every foot.
TestQp mpc_like_qp(int feet, double alpha, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 3 * feet;
  TestQp qp = test::friction_qp(feet, 0.6, 10.0, 666.0, 0);
  Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n + 13, n, [&] { return 0.05 * normal(rng); });
  qp.H = B.transpose() * B + alpha * Eigen::MatrixXd::Identity(n, n);
  qp.g = Eigen::VectorXd::NullaryExpr(n, [&] { return 20.0 * normal(rng); });
  return qp;
}

TEST(LeastDistance, ForceProblemsMatchThePreviousSolver) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    const int feet = 4 + trial % 40;
    const TestQp qp = mpc_like_qp(feet, trial % 2 ? 1e-2 : 1e-4, rng);
    const Pair p = solve_both(qp);
    ASSERT_EQ(p.previous.status, QpStatus::kOptimal) << trial;
    ASSERT_EQ(p.ldp.status, QpStatus::kOptimal) << trial;
    EXPECT_LT(relative_difference(p.U_ldp, p.U_previous), 1e-6) << trial;
  }
}

TEST(LeastDistance, CompressedRowsGiveTheDenseResult) {
  std::mt19937 rng(12);
  const TestQp qp = mpc_like_qp(20, 1e-3, rng);
  LeastDistanceSolver solver(qp.n(), qp.m());
  CompressedRows rows(qp.m(), 2 * qp.m());
  ASSERT_TRUE(rows.assign(qp.C));
  Eigen::VectorXd U1(qp.n()), U2(qp.n()), l1(qp.m()), l2(qp.m());
  ASSERT_EQ(solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U1, l1).status, QpStatus::kOptimal);
  ASSERT_EQ(solver.solve(qp.H, qp.g, rows.view(), qp.lb, qp.ub, U2, l2).status, QpStatus::kOptimal);
  EXPECT_EQ((U1 - U2).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ((l1 - l2).lpNorm<Eigen::Infinity>(), 0.0);
  CompressedRows small(qp.m(), qp.m());  // capacity below the nonzeros
  EXPECT_FALSE(small.assign(qp.C));
}

// A solver built for compressed rows only (the MPC's) reserves nothing for a dense C: it refuses
// one, and gives the compressed rows the very result of a solver that accepts both forms.
// The HessianFactor entry (the one the MPC's stage-wise factor takes) with the dense factor gives
// the H entry's result bit for bit, on random problems, well and badly conditioned, and on the
// ill-conditioned and badly scaled files of tests/data/qp (statuses included).
TEST(LeastDistance, FactorEntryGivesTheDenseEntrysResult) {
  std::vector<QpProblem> problems;
  for (const char* name : {"ill_conditioned_hessian.txt", "ill_conditioned_tridiagonal.txt",
                           "ill_conditioned_scaled_rows.txt", "badly_scaled_rows.txt", "near_dependent_rows.txt"})
    problems.push_back(read_qp(std::string(CMPC_SOURCE_DIR) + "/tests/data/qp/" + name));
  std::mt19937 rng(21);
  for (int i = 0; i < 20; ++i) {
    const TestQp qp = i < 10 ? test::random_feasible_qp(8 + 4 * i, 12 + 6 * i, rng) : mpc_like_qp(4 + i, 1e-6, rng);
    problems.push_back(QpProblem{qp.H, qp.g, qp.C, qp.lb, qp.ub, {}});
  }
  int optimal = 0;
  for (const QpProblem& p : problems) {
    const int n = static_cast<int>(p.H.rows()), m = static_cast<int>(p.C.rows());
    LeastDistanceSolver solver(n, m);
    CompressedRows rows(m, std::max(1, m * n));
    ASSERT_TRUE(rows.assign(p.C));
    CompressedRowsView view = rows.view();
    view.cols = n;
    Eigen::VectorXd U1(n), U2(n), l1(m), l2(m);
    const QpInfo a = solver.solve(p.H, p.g, view, p.lb, p.ub, U1, l1);
    DenseCholeskyFactor factor(n);
    ASSERT_TRUE(factor.factorize(p.H));
    const QpInfo b = solver.solve(factor, p.g, view, p.lb, p.ub, U2, l2);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(U1, U2);
    EXPECT_EQ(l1, l2);
    optimal += a.status == QpStatus::kOptimal;
  }
  EXPECT_GE(optimal, 20);
}

TEST(LeastDistance, CompressedOnlySolverRefusesADenseCAndGivesTheSameResult) {
  std::mt19937 rng(13);
  const TestQp qp = mpc_like_qp(20, 1e-3, rng);
  LeastDistanceSolver both(qp.n(), qp.m()), compressed(qp.n(), qp.m(), QpSettings{}, ConstraintInput::kCompressed);
  CompressedRows rows(qp.m(), 2 * qp.m());
  ASSERT_TRUE(rows.assign(qp.C));
  Eigen::VectorXd U1(qp.n()), U2(qp.n()), l1(qp.m()), l2(qp.m());
  EXPECT_EQ(compressed.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U2, l2).status, QpStatus::kInvalidInput);
  ASSERT_EQ(both.solve(qp.H, qp.g, rows.view(), qp.lb, qp.ub, U1, l1).status, QpStatus::kOptimal);
  ASSERT_EQ(compressed.solve(qp.H, qp.g, rows.view(), qp.lb, qp.ub, U2, l2).status, QpStatus::kOptimal);
  EXPECT_EQ((U1 - U2).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ((l1 - l2).lpNorm<Eigen::Infinity>(), 0.0);
  // without constraint rows a dense C is nothing to store: accepted
  Eigen::VectorXd U3(qp.n());
  const Eigen::MatrixXd none(0, qp.n());
  const Eigen::VectorXd empty(0);
  EXPECT_EQ(compressed.solve(qp.H, qp.g, none, empty, empty, U3).status, QpStatus::kOptimal);
}

// The MPC's own QPs: `cmpc qp dump` writes each bench case's condensed QP with the MPC's solution
// (now from the least-distance solver); the previous solver must find the same U.
TEST(LeastDistance, BenchCaseQpsMatchThePreviousSolver) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "cmpc_ldp_bench_cases";
  std::filesystem::create_directories(dir);
  for (const char* name : {"stand", "trot", "bound", "gallop", "stand16"}) {
    const std::string file = (dir / (std::string(name) + ".qp")).string();
    const std::string command = std::string(CMPC_BINARY) + " qp dump --case " + name + " --out " + file + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const QpProblem dump = read_qp(file);
    ASSERT_TRUE(dump.U.has_value()) << name;
    const TestQp qp{dump.H, dump.C, dump.g, dump.lb, dump.ub};
    const Pair p = solve_both(qp);
    ASSERT_EQ(p.previous.status, QpStatus::kOptimal) << name;
    ASSERT_EQ(p.ldp.status, QpStatus::kOptimal) << name;
    EXPECT_LT(relative_difference(p.U_ldp, p.U_previous), 1e-6) << name;
    EXPECT_LT(relative_difference(*dump.U, p.U_previous), 1e-6) << name;
    const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, p.U_ldp, p.lambda_ldp, 1e-7);
    EXPECT_EQ(kkt.status, QpStatus::kOptimal) << name << " stat " << kkt.stationarity << " primal "
                                              << kkt.primal_infeasibility << " comp " << kkt.complementarity;
  }
}

}  // namespace
}  // namespace cmpc
