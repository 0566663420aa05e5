#include "cmpc/qp/interior_point.hpp"

#include <gtest/gtest.h>

#include <random>

#include "cmpc/qp/dual_active_set.hpp"
#include "qp_test_problems.hpp"

namespace cmpc {
namespace {

using test::TestQp;

TEST(InteriorPoint, RandomProblemsPassKktCertificate) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> size(12, 200);
  for (int trial = 0; trial < 120; ++trial) {
    const int n = trial < 100 ? size(rng) % 60 + 12 : size(rng);
    const TestQp qp = test::random_feasible_qp(n, 2 * n, rng);
    InteriorPointSolver solver(n, 2 * n);
    Eigen::VectorXd U(n), lambda(2 * n);
    const QpInfo info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    ASSERT_EQ(info.status, QpStatus::kOptimal) << qp_status_name(info.status) << " trial " << trial << " n " << n << " it " << info.iterations
                                               << " stat " << info.stationarity << " primal "
                                               << info.primal_infeasibility << " comp " << info.complementarity;
    const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda, 1e-8);
    EXPECT_EQ(kkt.status, QpStatus::kOptimal) << "trial " << trial;
  }
}

TEST(InteriorPoint, AgreesWithDualActiveSet) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> size(12, 200);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = trial < 80 ? size(rng) % 60 + 12 : size(rng);
    const int m = trial % 3 == 0 ? n / 2 : 2 * n;
    const TestQp qp = test::random_feasible_qp(n, m, rng);
    InteriorPointSolver ipm(n, m);
    DualActiveSetSolver as(n, m);
    Eigen::VectorXd U_ipm(n), U_as(n);
    const QpInfo info_ipm = ipm.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U_ipm);
    const QpInfo info_as = as.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U_as);
    ASSERT_EQ(info_ipm.status, QpStatus::kOptimal) << trial;
    ASSERT_EQ(info_as.status, QpStatus::kOptimal) << trial;
    EXPECT_LT((U_ipm - U_as).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, U_as.lpNorm<Eigen::Infinity>()))
        << "trial " << trial << " n " << n;
    EXPECT_NEAR(info_ipm.objective, info_as.objective, 1e-8 * std::max(1.0, std::abs(info_as.objective)));
  }
}

}  // namespace
}  // namespace cmpc
