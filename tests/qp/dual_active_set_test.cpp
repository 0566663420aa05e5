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

namespace cmpc {
namespace {

TEST(DualActiveSet, SparseRowsMatchDensePath) {
  // rows with 2-3 nonzeros take the row-compressed path; the same rows plus one tiny dense
  // row (forcing the dense path) must give the same solution
  std::mt19937 rng(41);
  std::uniform_int_distribution<int> column(0, 59);
  for (int trial = 0; trial < 30; ++trial) {
    test::TestQp qp = test::random_feasible_qp(60, 120, rng);
    Eigen::MatrixXd sparse = Eigen::MatrixXd::Zero(120, 60);
    for (int i = 0; i < 120; ++i)
      for (int k = 0; k < 3; ++k) sparse(i, column(rng)) = qp.C(i, k);
    // re-centre the bounds on a feasible point of the sparse rows
    const Eigen::VectorXd U_f = Eigen::VectorXd::Random(60);
    const Eigen::VectorXd shift = sparse * U_f;
    for (int i = 0; i < 120; ++i) {
      const bool equality = qp.lb[i] == qp.ub[i];
      qp.lb[i] = equality ? shift[i] : (std::isfinite(qp.lb[i]) ? shift[i] - 0.5 : -test::kInfBound);
      qp.ub[i] = equality ? shift[i] : (std::isfinite(qp.ub[i]) ? shift[i] + 0.5 : test::kInfBound);
    }
    qp.C = sparse;
    Eigen::VectorXd U_sparse, lambda;
    const QpInfo info = solve_as(qp, &U_sparse, &lambda);
    ASSERT_EQ(info.status, QpStatus::kOptimal) << trial;
    EXPECT_EQ(check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U_sparse, lambda, 1e-8).status, QpStatus::kOptimal) << trial;
    test::TestQp dense = qp;
    dense.C.conservativeResize(121, 60);
    dense.C.row(120).setConstant(1e-3);
    dense.lb.conservativeResize(121);
    dense.ub.conservativeResize(121);
    dense.lb[120] = -test::kInfBound;
    dense.ub[120] = test::kInfBound;
    // 25% threshold: pad to make the matrix dense enough
    dense.C.conservativeResize(121 + 40, 60);
    dense.C.bottomRows(40).setConstant(1e-3);
    dense.lb.conservativeResize(161);
    dense.ub.conservativeResize(161);
    dense.lb.tail(40).setConstant(-test::kInfBound);
    dense.ub.tail(40).setConstant(test::kInfBound);
    Eigen::VectorXd U_dense, lambda_dense;
    ASSERT_EQ(solve_as(dense, &U_dense, &lambda_dense).status, QpStatus::kOptimal) << trial;
    EXPECT_LT((U_sparse - U_dense).lpNorm<Eigen::Infinity>(), 1e-9) << trial;
  }
}

}  // namespace
}  // namespace cmpc
