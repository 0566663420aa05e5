#include "cmpc/qp/dual_active_set.hpp"

#include <gtest/gtest.h>

#include <random>

#include "qp_test_problems.hpp"

namespace cmpc {
namespace {

using test::TestQp;

QpInfo solve_as(const TestQp& qp, Eigen::VectorXd* U, Eigen::VectorXd* lambda, const QpSettings& s = {}) {
  DualActiveSetSolver solver(qp.n(), qp.m(), s);
  U->resize(qp.n());
  lambda->resize(qp.m());
  return solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, *U, *lambda);
}

TEST(DualActiveSet, RandomProblemsPassKktCertificate) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(12, 200);
  int total_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = trial < 150 ? size(rng) % 80 + 12 : size(rng);
    const int m = 2 * n;
    const TestQp qp = test::random_feasible_qp(n, m, rng);
    Eigen::VectorXd U, lambda;
    const QpInfo info = solve_as(qp, &U, &lambda);
    ASSERT_EQ(info.status, QpStatus::kOptimal) << "trial " << trial << " n " << n << " it " << info.iterations << " act " << info.active_constraints << " primal " << info.primal_infeasibility << " stat " << info.stationarity << " dual " << info.dual_infeasibility;
    const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda, 1e-8);
    EXPECT_EQ(kkt.status, QpStatus::kOptimal)
        << "trial " << trial << " n " << n << " stat " << kkt.stationarity << " primal "
        << kkt.primal_infeasibility << " dual " << kkt.dual_infeasibility << " comp " << kkt.complementarity;
    EXPECT_NEAR(kkt.objective, info.objective, 1e-8 * std::max(1.0, std::abs(info.objective)));
    total_active += info.active_constraints;
  }
  EXPECT_GT(total_active, 200 * 5);  // the problems really are constrained
}

}  // namespace
}  // namespace cmpc
