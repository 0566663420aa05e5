// Ill-conditioned and badly scaled QPs (tests/data/qp/ill_conditioned_*.txt, badly_scaled_rows.txt,
// near_dependent_rows.txt): every solver's answer is either right (the Goldfarb-Idnani and the
// interior-point answers, which agree, to 1e-6 relative) or an honest non-optimal status, never
// optimal and wrong. And the least-distance solver (the default) against the interior point on
// random problems, well conditioned and not.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <string>
#include <tuple>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"
#include "cmpc/qp/qp_io.hpp"
#include "qp_test_problems.hpp"
#include "support/allocation_counter.hpp"

namespace cmpc {
namespace {

using test::TestQp;

constexpr double kAgreement = 1e-6;  // relative, inf-norm

const char* const kFiles[] = {
    "ill_conditioned_hessian.txt",      // dense H, condition 1e9
    "ill_conditioned_tridiagonal.txt",  // tridiagonal H, diagonal 1..1e9
    "ill_conditioned_scaled_rows.txt",  // tridiagonal H (condition ~1e9), rows scaled 1e-5..1e5
    "badly_scaled_rows.txt",            // dense H condition 1e8, rows scaled 1e-6..1e6
    "near_dependent_rows.txt",          // H condition 1e6, 10 pairs of rows 1e-9 rad apart
};

QpProblem load(const std::string& name) { return read_qp(std::string(CMPC_SOURCE_DIR) + "/tests/data/qp/" + name); }

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}

double condition_number(const Eigen::MatrixXd& H) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
}

enum class Method { kActiveSet, kLeastDistance, kLeastDistanceCompressed, kInteriorPoint };

struct Result {
  QpInfo info;
  Eigen::VectorXd U, lambda;
};

Result run(Method method, const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& C,
           const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
  const int n = static_cast<int>(H.rows()), m = static_cast<int>(C.rows());
  Result r;
  r.U = Eigen::VectorXd::Zero(n);
  r.lambda = Eigen::VectorXd::Zero(m);
  if (method == Method::kActiveSet) {
    DualActiveSetSolver solver(n, m);
    r.info = solver.solve(H, g, C, lb, ub, r.U, r.lambda);
  } else if (method == Method::kLeastDistance) {
    LeastDistanceSolver solver(n, m);
    r.info = solver.solve(H, g, C, lb, ub, r.U, r.lambda);
  } else if (method == Method::kLeastDistanceCompressed) {
    LeastDistanceSolver solver(n, m);
    CompressedRows rows(m, m * n);
    EXPECT_TRUE(rows.assign(C));
    CompressedRowsView view = rows.view();
    view.cols = n;
    r.info = solver.solve(H, g, view, lb, ub, r.U, r.lambda);
  } else {
    InteriorPointSolver solver(n, m);
    r.info = solver.solve(H, g, C, lb, ub, r.U, r.lambda);
  }
  return r;
}

// The solver's own acceptance test: what "optimal" promises about the reported residuals.
bool within_own_tolerance(Method method, const QpInfo& info) {
  const QpSettings settings;
  if (method != Method::kInteriorPoint) return kkt_tolerance_ratio(info, settings) <= 1.0;
  return std::max({info.stationarity, info.primal_infeasibility, info.dual_infeasibility, info.complementarity}) <=
         settings.ipm_tolerance;
}

// The reference answer: Goldfarb-Idnani and the interior point, required to agree.
Result reference(const QpProblem& qp) {
  const Result as = run(Method::kActiveSet, qp.H, qp.g, qp.C, qp.lb, qp.ub);
  const Result ipm = run(Method::kInteriorPoint, qp.H, qp.g, qp.C, qp.lb, qp.ub);
  EXPECT_EQ(as.info.status, QpStatus::kOptimal);
  EXPECT_EQ(ipm.info.status, QpStatus::kOptimal);
  EXPECT_LT(relative_difference(ipm.U, as.U), kAgreement) << "the two reference solvers disagree";
  return as;
}

// The data are what their names say (otherwise the tests below prove nothing).
TEST(IllConditionedData, FilesAreIllConditionedOrBadlyScaled) {
  for (const char* name : kFiles) {
    const QpProblem qp = load(name);
    const double condition = condition_number(qp.H);
    const Eigen::VectorXd row_norm = qp.C.rowwise().norm();
    const double row_spread = row_norm.maxCoeff() / row_norm.minCoeff();
    const std::string file = name;
    if (file == "near_dependent_rows.txt") {
      EXPECT_GT(condition, 1e5) << name;
      double min_angle_rad = 1.0;
      for (int i = 0; i + 1 < qp.m(); ++i) {
        const double cosine = qp.C.row(i).dot(qp.C.row(i + 1)) / (row_norm[i] * row_norm[i + 1]);
        min_angle_rad = std::min(min_angle_rad, std::sqrt(std::max(0.0, 2.0 * (1.0 - cosine))));
      }
      EXPECT_LT(min_angle_rad, 1e-7) << name;
    } else {
      EXPECT_GT(condition, 1e8) << name;
      EXPECT_LT(condition, 1e11) << name;  // still numerically positive definite
    }
    if (file.find("scaled_rows") != std::string::npos) {
      EXPECT_GT(row_spread, 1e8) << name;
    }
    // the committed U block is the reference answer (the CLI test compares against it)
    ASSERT_TRUE(qp.U.has_value()) << name;
    const Result ref = reference(qp);
    EXPECT_LT(relative_difference(*qp.U, ref.U), kAgreement) << name;
  }
}

class IllConditioned : public ::testing::TestWithParam<std::tuple<const char*, Method>> {};

TEST_P(IllConditioned, OptimalMeansRightElseAnHonestStatus) {
  const auto [name, method] = GetParam();
  const QpProblem qp = load(name);
  const Result ref = reference(qp);
  const Result r = run(method, qp.H, qp.g, qp.C, qp.lb, qp.ub);
  if (r.info.status != QpStatus::kOptimal) {
    // feasible and strictly convex: the only honest failures are numerical ones
    EXPECT_TRUE(r.info.status == QpStatus::kNumericalFailure || r.info.status == QpStatus::kIterationLimit)
        << qp_status_name(r.info.status);
    return;
  }
  EXPECT_TRUE(within_own_tolerance(method, r.info))
      << "optimal with residuals above the tolerance: stat " << r.info.stationarity << " primal "
      << r.info.primal_infeasibility << " dual " << r.info.dual_infeasibility << " comp " << r.info.complementarity;
  const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, r.U, r.lambda, 1e-8);
  EXPECT_EQ(kkt.status, QpStatus::kOptimal) << "stat " << kkt.stationarity << " primal " << kkt.primal_infeasibility
                                            << " comp " << kkt.complementarity;
  EXPECT_LT(relative_difference(r.U, ref.U), kAgreement);
  // the interior point stops at a relative gap of 1e-9: its objective is that close, not closer
  EXPECT_NEAR(r.info.objective, ref.info.objective, 1e-8 * std::abs(ref.info.objective));
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<const char*, Method>>& info) {
  std::string file = std::get<0>(info.param);
  file = file.substr(0, file.find('.'));
  std::string name;
  for (std::size_t i = 0; i < file.size(); ++i)  // snake_case to CamelCase
    name += (i == 0 || file[i - 1] == '_') ? static_cast<char>(std::toupper(file[i])) : file[i];
  name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
  switch (std::get<1>(info.param)) {
    case Method::kActiveSet: return name + "_ActiveSet";
    case Method::kLeastDistance: return name + "_LeastDistance";
    case Method::kLeastDistanceCompressed: return name + "_LeastDistanceCompressed";
    case Method::kInteriorPoint: return name + "_InteriorPoint";
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Qp, IllConditioned,
                         ::testing::Combine(::testing::ValuesIn(kFiles),
                                            ::testing::Values(Method::kActiveSet, Method::kLeastDistance,
                                                              Method::kLeastDistanceCompressed,
                                                              Method::kInteriorPoint)),
                         case_name);

// Before refinement the least-distance solver returned optimal-and-wrong on all of these
// (primal infeasibility 5e-9..3e-4, U off by up to 6e-4); refinement on the final working set
// makes it right, not merely honest.
TEST(LeastDistance, RefinementRecoversIllConditionedFiles) {
  for (const char* name : kFiles) {
    const QpProblem qp = load(name);
    const Result r = run(Method::kLeastDistance, qp.H, qp.g, qp.C, qp.lb, qp.ub);
    ASSERT_EQ(r.info.status, QpStatus::kOptimal) << name << ": " << qp_status_name(r.info.status) << " primal "
                                                 << r.info.primal_infeasibility;
    EXPECT_LT(relative_difference(r.U, *qp.U), kAgreement) << name;
  }
}

// A point the solver cannot make accurate is reported as such: with a primal tolerance below
// what double precision can reach on this H, refinement cannot succeed.
TEST(LeastDistance, UnreachableToleranceGivesNumericalFailureWithResiduals) {
  const QpProblem qp = load("ill_conditioned_scaled_rows.txt");
  QpSettings settings;
  settings.primal_tolerance = 1e-30;
  for (const bool least_distance : {true, false}) {
    Eigen::VectorXd U(qp.n()), lambda(qp.m());
    QpInfo info;
    if (least_distance) {
      LeastDistanceSolver solver(qp.n(), qp.m(), settings);
      info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    } else {
      DualActiveSetSolver solver(qp.n(), qp.m(), settings);
      info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    }
    EXPECT_EQ(info.status, QpStatus::kNumericalFailure) << least_distance;
    EXPECT_GT(std::max(info.primal_infeasibility, info.complementarity), 1e-30) << least_distance;  // reported
    EXPECT_TRUE(U.allFinite());
    // the point returned is still the accurate one (refinement kept the better point)
    EXPECT_LT(relative_difference(U, *qp.U), kAgreement) << least_distance;
  }
}

// Refinement (and the fall-back to the better point) stays allocation free. A primal tolerance
// of 1e-30 forces every refinement pass and the revert; the files need refinement by default.
TEST(QpAllocation, RefinementDoesNotAllocate) {
  const QpProblem qp = load("ill_conditioned_tridiagonal.txt");
  QpSettings unreachable;
  unreachable.primal_tolerance = 1e-30;
  LeastDistanceSolver ldp(qp.n(), qp.m()), ldp_strict(qp.n(), qp.m(), unreachable);
  DualActiveSetSolver as(qp.n(), qp.m()), as_strict(qp.n(), qp.m(), unreachable);
  CompressedRows rows(qp.m(), qp.m() * qp.n());
  ASSERT_TRUE(rows.assign(qp.C));
  CompressedRowsView view = rows.view();
  view.cols = qp.n();
  Eigen::VectorXd U(qp.n()), lambda(qp.m());
  QpInfo info[5];
  long count = 0;
  {
    test::AllocationCounter counter;
    info[0] = ldp.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    info[1] = ldp.solve(qp.H, qp.g, view, qp.lb, qp.ub, U, lambda);
    info[2] = as.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    info[3] = ldp_strict.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    info[4] = as_strict.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda);
    count = counter.count();
  }
  EXPECT_EQ(count, 0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(info[i].status, QpStatus::kOptimal) << i;
  for (int i = 3; i < 5; ++i) EXPECT_EQ(info[i].status, QpStatus::kNumericalFailure) << i;
}

// Issue 2: the default solver checked directly against the independent interior point (not
// only through Goldfarb-Idnani, with which it shares dual_steps.hpp), hundreds of random feasible
// problems of 12 to 200 variables.
TEST(LeastDistance, RandomProblemsMatchTheInteriorPoint) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> size(12, 200);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = trial < 150 ? size(rng) % 80 + 12 : size(rng);
    const int m = trial % 4 == 0 ? n / 2 : 2 * n;
    const TestQp qp = test::random_feasible_qp(n, m, rng);
    const Result ldp = run(Method::kLeastDistance, qp.H, qp.g, qp.C, qp.lb, qp.ub);
    const Result ipm = run(Method::kInteriorPoint, qp.H, qp.g, qp.C, qp.lb, qp.ub);
    ASSERT_EQ(ldp.info.status, QpStatus::kOptimal) << "trial " << trial << " n " << n;
    ASSERT_EQ(ipm.info.status, QpStatus::kOptimal) << "trial " << trial << " n " << n;
    EXPECT_LT(relative_difference(ldp.U, ipm.U), kAgreement) << "trial " << trial << " n " << n;
    EXPECT_NEAR(ldp.info.objective, ipm.info.objective, 1e-8 * std::max(1.0, std::abs(ipm.info.objective)));
  }
}

// The same on badly conditioned random problems: H = D H0 D with D spread over up to 1e+-2
// (condition up to ~1e8) and rows scaled over 1e+-3. The default solver is either right or says
// it is not; the honest failures stay rare.
TEST(LeastDistance, RandomIllConditionedProblemsAreRightOrFlagged) {
  std::mt19937 rng(4711);
  std::uniform_int_distribution<int> size(12, 120);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int compared = 0, flagged = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int n = size(rng);
    TestQp qp = test::random_feasible_qp(n, 2 * n, rng);
    const double decades = 0.5 + 1.5 * (trial % 4) / 3.0;  // 0.5 .. 2
    const Eigen::VectorXd d = Eigen::VectorXd::NullaryExpr(n, [&] { return std::pow(10.0, decades * uniform(rng)); });
    qp.H = d.asDiagonal() * qp.H * d.asDiagonal();
    qp.g = d.asDiagonal() * qp.g;
    for (int i = 0; i < qp.m(); ++i) {
      const double s = std::pow(10.0, 3.0 * uniform(rng));
      qp.C.row(i) *= s;
      qp.lb[i] *= s;
      qp.ub[i] *= s;
    }
    const Result ldp = run(Method::kLeastDistance, qp.H, qp.g, qp.C, qp.lb, qp.ub);
    if (ldp.info.status != QpStatus::kOptimal) {
      EXPECT_EQ(ldp.info.status, QpStatus::kNumericalFailure) << "trial " << trial;
      ++flagged;
      continue;
    }
    EXPECT_LE(kkt_tolerance_ratio(ldp.info, QpSettings{}), 1.0) << "trial " << trial;
    const Result ipm = run(Method::kInteriorPoint, qp.H, qp.g, qp.C, qp.lb, qp.ub);
    if (ipm.info.status != QpStatus::kOptimal) continue;  // no reference
    ++compared;
    EXPECT_LT(relative_difference(ldp.U, ipm.U), kAgreement)
        << "trial " << trial << " n " << n << " condition " << condition_number(qp.H);
  }
  EXPECT_GE(compared, 100);
  EXPECT_LE(flagged, 6);
}

}  // namespace
}  // namespace cmpc
