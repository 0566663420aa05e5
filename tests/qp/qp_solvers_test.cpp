// Behaviour shared by the QP solvers: known solutions, degeneracy, infeasibility, limits,
// invalid input. Each test runs the dual active set (Goldfarb-Idnani), the least-distance dual
// active set (dense C and row-compressed C) and the interior point.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <random>
#include <string>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"
#include "qp_test_problems.hpp"

namespace cmpc {
namespace {

using test::kInfBound;
using test::TestQp;

enum class Method { kActiveSet, kLeastDistance, kLeastDistanceCompressed, kInteriorPoint };

struct Result {
  QpInfo info;
  Eigen::VectorXd U, lambda;
};

Result run(Method method, const TestQp& qp, const QpSettings& settings = {}) {
  Result r;
  r.U = Eigen::VectorXd::Constant(qp.n(), 123.0);
  r.lambda = Eigen::VectorXd::Zero(qp.m());
  if (method == Method::kActiveSet) {
    DualActiveSetSolver solver(qp.n(), qp.m(), settings);
    r.info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, r.U, r.lambda);
  } else if (method == Method::kLeastDistance) {
    LeastDistanceSolver solver(qp.n(), qp.m(), settings);
    r.info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, r.U, r.lambda);
  } else if (method == Method::kLeastDistanceCompressed) {
    LeastDistanceSolver solver(qp.n(), qp.m(), settings);
    CompressedRows rows(qp.m(), qp.m() * qp.n());
    EXPECT_TRUE(rows.assign(qp.C));
    CompressedRowsView view = rows.view();
    view.cols = qp.n();
    r.info = solver.solve(qp.H, qp.g, view, qp.lb, qp.ub, r.U, r.lambda);
  } else {
    InteriorPointSolver solver(qp.n(), qp.m(), settings);
    r.info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, r.U, r.lambda);
  }
  return r;
}

class BothSolvers : public ::testing::TestWithParam<Method> {};

std::string method_name(const ::testing::TestParamInfo<Method>& info) {
  switch (info.param) {
    case Method::kActiveSet: return "ActiveSet";
    case Method::kLeastDistance: return "LeastDistance";
    case Method::kLeastDistanceCompressed: return "LeastDistanceCompressed";
    case Method::kInteriorPoint: return "InteriorPoint";
  }
  return "unknown";
}

bool is_active_set(Method method) { return method != Method::kInteriorPoint; }

INSTANTIATE_TEST_SUITE_P(Qp, BothSolvers,
                         ::testing::Values(Method::kActiveSet, Method::kLeastDistance,
                                           Method::kLeastDistanceCompressed, Method::kInteriorPoint),
                         method_name);

void expect_certified(const TestQp& qp, const Result& r, double tol = 1e-8) {
  ASSERT_EQ(r.info.status, QpStatus::kOptimal) << qp_status_name(r.info.status) << " stat " << r.info.stationarity << " primal " << r.info.primal_infeasibility << " comp " << r.info.complementarity;
  const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, r.U, r.lambda, tol);
  EXPECT_EQ(kkt.status, QpStatus::kOptimal) << "stat " << kkt.stationarity << " primal " << kkt.primal_infeasibility
                                            << " dual " << kkt.dual_infeasibility << " comp " << kkt.complementarity;
}

TestQp small_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& C,
                const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
  return TestQp{H, C, g, lb, ub};
}

TEST_P(BothSolvers, UnconstrainedIsNewtonStep) {
  Eigen::MatrixXd H(3, 3);
  H << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d g(1, -2, 3);
  const TestQp qp = small_qp(H, g, Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), Eigen::VectorXd(0));
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  EXPECT_LT((r.U - H.llt().solve(-g)).norm(), 1e-12);
}

TEST_P(BothSolvers, BoxConstrainedSeparableIsClamped) {
  const int n = 40;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::VectorXd h = Eigen::VectorXd::NullaryExpr(n, [&] { return 1.5 + u(rng); });
  const Eigen::VectorXd g = Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * u(rng); });
  Eigen::VectorXd lb = Eigen::VectorXd::Constant(n, -1.0), ub = Eigen::VectorXd::Constant(n, 0.5);
  lb[0] = -kInfBound;
  ub[1] = kInfBound;
  lb[2] = ub[2] = 0.25;  // an equality
  const TestQp qp = small_qp(h.asDiagonal(), g, Eigen::MatrixXd::Identity(n, n), lb, ub);
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  const double tol = is_active_set(GetParam()) ? 1e-12 : 1e-8;  // an IPM stays slightly interior
  for (int i = 0; i < n; ++i) EXPECT_NEAR(r.U[i], std::clamp(-g[i] / h[i], lb[i], ub[i]), tol) << i;
}

TEST_P(BothSolvers, HandDerivedHalfPlane) {
  // min 0.5|x|^2 - x1 - x2  s.t.  x1 + x2 <= 1   ->   x = (0.5, 0.5), lambda = 0.5 (upper side)
  const TestQp qp = small_qp(Eigen::Matrix2d::Identity(), Eigen::Vector2d(-1, -1), Eigen::RowVector2d(1, 1),
                             Eigen::VectorXd::Constant(1, -kInfBound), Eigen::VectorXd::Constant(1, 1.0));
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  EXPECT_NEAR(r.U[0], 0.5, 1e-9);
  EXPECT_NEAR(r.U[1], 0.5, 1e-9);
  EXPECT_NEAR(r.lambda[0], 0.5, 1e-8);
  EXPECT_NEAR(r.info.objective, -0.75, 1e-9);
}

TEST_P(BothSolvers, HandDerivedLowerSideHasNegativeMultiplier) {
  // min 0.5|x|^2 + x1 + x2  s.t.  x1 + x2 >= 1 (upper +inf)   ->   x = (0.5, 0.5), lambda = -1.5
  const TestQp qp = small_qp(Eigen::Matrix2d::Identity(), Eigen::Vector2d(1, 1), Eigen::RowVector2d(1, 1),
                             Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, kInfBound));
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  EXPECT_NEAR(r.U[0], 0.5, 1e-9);
  EXPECT_NEAR(r.lambda[0], -1.5, 1e-8);
}

TEST_P(BothSolvers, DuplicateAndParallelRows) {
  // x1 + x2 <= 1 three times, 2x1 + 2x2 <= 1.5 (binding), -x1 - x2 >= -1 (same half plane)
  Eigen::MatrixXd C(5, 2);
  C << 1, 1, 1, 1, 1, 1, 2, 2, -1, -1;
  Eigen::VectorXd lb(5), ub(5);
  lb << -kInfBound, -kInfBound, -kInfBound, -kInfBound, -1.0;
  ub << 1.0, 1.0, 1.0, 1.5, kInfBound;
  const TestQp qp = small_qp(Eigen::Matrix2d::Identity(), Eigen::Vector2d(-1, -1), C, lb, ub);
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  EXPECT_NEAR(r.U[0], 0.375, 1e-9);
  EXPECT_NEAR(r.U[1], 0.375, 1e-9);
}

TEST_P(BothSolvers, EqualityRowsDuplicatedAndZeroRows) {
  // x1 - x2 = 0.2 twice, x3 = 1 through a row and its negative, zero rows with 0 in [lb, ub]
  Eigen::MatrixXd C(6, 3);
  C << 1, -1, 0, 1, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0;
  Eigen::VectorXd lb(6), ub(6);
  lb << 0.2, 0.2, 1.0, -1.0, -1.0, 0.0;
  ub << 0.2, 0.2, 1.0, -1.0, 1.0, 0.0;
  const TestQp qp = small_qp(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-1, -1, 0), C, lb, ub);
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  EXPECT_NEAR(r.U[0], 1.1, 1e-9);
  EXPECT_NEAR(r.U[1], 0.9, 1e-9);
  EXPECT_NEAR(r.U[2], 1.0, 1e-9);
}

TEST_P(BothSolvers, SwingFeetSixActiveRowsOnThreeVariables) {
  // 4 feet, 2 in swing (fz in [0,0] plus 4 friction rows: 6 active rows on 3 variables)
  const TestQp qp = test::friction_qp(4, 0.4, 10.0, 150.0, 2);
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r, 1e-7);
  for (int v = 0; v < 6; ++v) EXPECT_NEAR(r.U[v], 0.0, 1e-7) << v;  // swing feet carry nothing
  // stance feet: the cone binds (|fx| would be 30 > 0.4 fz): |fx| = 0.4 fz exactly
  for (int leg = 2; leg < 4; ++leg) EXPECT_NEAR(std::abs(r.U[3 * leg]), 0.4 * r.U[3 * leg + 2], 1e-7);
}

TEST_P(BothSolvers, MostConstraintsActive) {
  std::mt19937 rng(21);
  const TestQp qp = test::random_feasible_qp(30, 90, rng, 0.3);
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r);
  const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, r.U, r.lambda, 1e-7);
  EXPECT_GE(kkt.active_constraints, 25);
}

TEST_P(BothSolvers, BadlyScaledProblem) {
  std::mt19937 rng(5);
  TestQp qp = test::random_feasible_qp(20, 40, rng);
  // rows and variables scaled over 1e-4..1e4
  for (int i = 0; i < qp.m(); ++i) {
    const double s = std::pow(10.0, -4 + 8.0 * i / (qp.m() - 1));
    qp.C.row(i) *= s;
    if (std::isfinite(qp.lb[i])) qp.lb[i] *= s;
    if (std::isfinite(qp.ub[i])) qp.ub[i] *= s;
  }
  const Result r = run(GetParam(), qp);
  expect_certified(qp, r, 1e-7);
  const Result ref = run(Method::kActiveSet, qp);
  EXPECT_LT((r.U - ref.U).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, ref.U.lpNorm<Eigen::Infinity>()));
}

TEST_P(BothSolvers, LowerAboveUpperIsInfeasible) {
  TestQp qp = test::friction_qp(2, 0.6, 10.0, 150.0, 0);
  qp.lb[4] = 20.0;  // fz in [20, 5]: f_min > f_max
  qp.ub[4] = 5.0;
  const Result r = run(GetParam(), qp);
  EXPECT_EQ(r.info.status, QpStatus::kInfeasible) << qp_status_name(r.info.status);
  EXPECT_TRUE(r.U.allFinite());
}

TEST_P(BothSolvers, IncompatibleRowsAreInfeasible) {
  // fz >= 10 and friction-like rows fx + fz <= 0, -fx + fz <= 0 (together fz <= 0)
  Eigen::MatrixXd C(3, 3);
  C << 0, 0, 1, 1, 0, 1, -1, 0, 1;
  Eigen::VectorXd lb(3), ub(3);
  lb << 10.0, -kInfBound, -kInfBound;
  ub << kInfBound, 0.0, 0.0;
  const TestQp qp = small_qp(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3), C, lb, ub);
  const Result r = run(GetParam(), qp);
  EXPECT_EQ(r.info.status, QpStatus::kInfeasible) << qp_status_name(r.info.status);
  EXPECT_TRUE(r.U.allFinite());
}

TEST_P(BothSolvers, InfeasibleZeroRow) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 2);
  C(0, 0) = 1.0;
  Eigen::VectorXd lb(2), ub(2);
  lb << -1.0, 1.0;  // 0 in [1, 2] impossible
  ub << 1.0, 2.0;
  const TestQp qp = small_qp(Eigen::Matrix2d::Identity(), Eigen::Vector2d(1, 1), C, lb, ub);
  EXPECT_EQ(run(GetParam(), qp).info.status, QpStatus::kInfeasible);
}

TEST_P(BothSolvers, IterationCapHonoured) {
  std::mt19937 rng(8);
  const TestQp qp = test::random_feasible_qp(40, 80, rng);
  QpSettings settings;
  settings.max_iterations = 1;
  settings.ipm_max_iterations = 1;
  const Result r = run(GetParam(), qp, settings);
  EXPECT_EQ(r.info.status, QpStatus::kIterationLimit) << qp_status_name(r.info.status);
  EXPECT_LE(r.info.iterations, 1);
  EXPECT_TRUE(r.U.allFinite());
  EXPECT_TRUE(r.lambda.allFinite());
}

TEST_P(BothSolvers, NonPositiveDefiniteHessianRefused) {
  Eigen::Matrix2d H;
  H << 1, 2, 2, 1;  // eigenvalues 3, -1
  const TestQp qp = small_qp(H, Eigen::Vector2d(1, 1), Eigen::RowVector2d(1, 0), Eigen::VectorXd::Constant(1, -1),
                             Eigen::VectorXd::Constant(1, 1));
  const Result r = run(GetParam(), qp);
  EXPECT_EQ(r.info.status, QpStatus::kNumericalFailure);
  EXPECT_TRUE(r.U.isZero());
  TestQp singular = qp;
  singular.H << 1, 1, 1, 1;  // semidefinite
  EXPECT_EQ(run(GetParam(), singular).info.status, QpStatus::kNumericalFailure);
}

TEST_P(BothSolvers, InvalidInputRejectedWithoutCrash) {
  std::mt19937 rng(9);
  const TestQp qp = test::random_feasible_qp(10, 20, rng);
  const Method method = GetParam();
  auto solve = [&](int max_n, int max_m, const TestQp& p, Eigen::Index U_size, Eigen::Index lambda_size) {
    Eigen::VectorXd U = Eigen::VectorXd::Zero(U_size), lambda = Eigen::VectorXd::Zero(lambda_size);
    if (method == Method::kActiveSet) {
      DualActiveSetSolver s(max_n, max_m);
      return s.solve(p.H, p.g, p.C, p.lb, p.ub, U, lambda).status;
    }
    if (method == Method::kLeastDistance || method == Method::kLeastDistanceCompressed) {
      LeastDistanceSolver s(max_n, max_m);
      return s.solve(p.H, p.g, p.C, p.lb, p.ub, U, lambda).status;
    }
    InteriorPointSolver s(max_n, max_m);
    return s.solve(p.H, p.g, p.C, p.lb, p.ub, U, lambda).status;
  };
  EXPECT_EQ(solve(10, 20, qp, 10, 20), QpStatus::kOptimal);
  EXPECT_EQ(solve(9, 20, qp, 10, 20), QpStatus::kInvalidInput);   // n above capacity
  EXPECT_EQ(solve(10, 19, qp, 10, 20), QpStatus::kInvalidInput);  // m above capacity
  EXPECT_EQ(solve(10, 20, qp, 9, 20), QpStatus::kInvalidInput);   // U size
  EXPECT_EQ(solve(10, 20, qp, 10, 21), QpStatus::kInvalidInput);  // lambda size
  TestQp bad = qp;
  bad.g.resize(9);
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.lb.resize(19);
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.C.conservativeResize(20, 9);
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.H(3, 4) = std::nan("");
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.g[2] = kInfBound;
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.C(5, 5) = std::nan("");
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.ub[1] = std::nan("");
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
  bad = qp;
  bad.lb[1] = kInfBound;
  EXPECT_EQ(solve(10, 20, bad, 10, 20), QpStatus::kInvalidInput);
}

// The one positive-definiteness test of the three solvers, on hand-made factors.
TEST(QpPositiveDefinite, PivotsRelativeToTheLargestDiagonal) {
  const Eigen::Matrix2d H = Eigen::Vector2d(4.0, 1.0).asDiagonal();
  Eigen::Matrix2d L = Eigen::Vector2d(2.0, 1.0).asDiagonal();
  EXPECT_TRUE(cholesky_is_positive_definite(H, L));
  L(1, 1) = 1e-7;  // pivot^2 = 1e-14 * max H_ii / 4: below the tolerance
  EXPECT_FALSE(cholesky_is_positive_definite(H, L));
  L(1, 1) = 3.0 * std::sqrt(kPositiveDefiniteTolerance);  // pivot^2 = 9/4 of the tolerance * max H_ii
  EXPECT_TRUE(cholesky_is_positive_definite(H, L));
  EXPECT_FALSE(cholesky_is_positive_definite(Eigen::Matrix2d::Zero(), L));  // max H_ii must be positive
}

TEST(QpKktCheck, DetectsWrongSolutions) {
  const TestQp qp = small_qp(Eigen::Matrix2d::Identity(), Eigen::Vector2d(-1, -1), Eigen::RowVector2d(1, 1),
                             Eigen::VectorXd::Constant(1, -kInfBound), Eigen::VectorXd::Constant(1, 1.0));
  const Eigen::Vector2d U(0.5, 0.5);
  Eigen::VectorXd lambda = Eigen::VectorXd::Constant(1, 0.5);
  EXPECT_EQ(check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda).status, QpStatus::kOptimal);
  const QpInfo off = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, Eigen::Vector2d(0.6, 0.5), lambda);
  EXPECT_GT(off.primal_infeasibility, 1e-3);
  EXPECT_GT(off.stationarity, 1e-3);
  lambda[0] = -0.5;  // wrong sign: pushes against an infinite lower bound
  const QpInfo sign = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
  EXPECT_GT(sign.dual_infeasibility, 0.1);
  EXPECT_NE(sign.status, QpStatus::kOptimal);
  // inactive row with a multiplier: complementarity
  const QpInfo comp = check_kkt(qp.H, qp.g, qp.C, qp.lb, Eigen::VectorXd::Constant(1, 2.0), U,
                                Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_GT(comp.complementarity, 0.1);
  EXPECT_EQ(check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, Eigen::VectorXd(2)).status, QpStatus::kInvalidInput);
}

}  // namespace
}  // namespace cmpc
