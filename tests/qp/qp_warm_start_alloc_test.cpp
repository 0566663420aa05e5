// Warm starts of the dual active-set solvers, factorisation reuse, and the no-allocation guarantee of
// both solvers (global operator new/delete counted only while a thread_local flag is set, so
// the override is harmless to every other test of the binary).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"
#include "qp_test_problems.hpp"
#include "support/allocation_counter.hpp"

namespace cmpc {
namespace {

using test::TestQp;

using test::AllocationCounter;

TEST(QpAllocation, CounterSeesAllocations) {  // the test below can fail
  long count = 0;
  {
    AllocationCounter counter;
    std::vector<double> v(100);
    v[3] = 1.0;
    count = counter.count();
  }
  EXPECT_GE(count, 1);
}

TEST(QpAllocation, SolvesDoNotAllocate) {
  std::mt19937 rng(4);
  DualActiveSetSolver as(220, 440);
  LeastDistanceSolver ldp(220, 440);
  LeastDistanceSolver ldp_compressed(220, 440, QpSettings{}, ConstraintInput::kCompressed);
  CompressedRows rows(440, 440 * 220);
  InteriorPointSolver ipm(220, 440);
  Eigen::VectorXd U(220), lambda(440);
  std::vector<std::int8_t> warm(440);
  for (int n : {12, 60, 120, 200, 220}) {
    const TestQp qp = test::random_feasible_qp(n, 2 * n, rng);
    auto Ub = U.head(n);
    auto lb = lambda.head(2 * n);
    long as_count = 0, warm_count = 0, ipm_count = 0;
    QpInfo a, w, b;
    {
      AllocationCounter counter;
      a = as.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, Ub, lb);
      as_count = counter.count();
    }
    std::copy(as.working_set().begin(), as.working_set().end(), warm.begin());
    {
      AllocationCounter counter;
      w = as.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, Ub, lb, std::span<const std::int8_t>(warm.data(), 2 * n));
      warm_count = counter.count();
    }
    {
      AllocationCounter counter;
      b = ipm.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, Ub, lb);
      ipm_count = counter.count();
    }
    ASSERT_TRUE(rows.assign(qp.C));
    long ldp_count = 0;
    QpInfo l1, l2, l3;
    {
      AllocationCounter counter;
      l1 = ldp.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, Ub, lb);
      std::copy(ldp.working_set().begin(), ldp.working_set().end(), warm.begin());
      l2 = ldp.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, Ub, lb, std::span<const std::int8_t>(warm.data(), 2 * n));
      l3 = ldp.solve(qp.H, qp.g, rows.view(), qp.lb, qp.ub, Ub, lb, std::span<const std::int8_t>(warm.data(), 2 * n));
      ldp_count = counter.count();
    }
    long compressed_count = 0;
    QpInfo l4;
    {
      AllocationCounter counter;
      l4 = ldp_compressed.solve(qp.H, qp.g, rows.view(), qp.lb, qp.ub, Ub, lb);
      compressed_count = counter.count();
    }
    EXPECT_EQ(l4.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(compressed_count, 0) << "least distance, compressed only, n " << n;
    EXPECT_EQ(l1.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(l2.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(l3.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(ldp_count, 0) << "least distance (cold, warm, compressed), n " << n;
    EXPECT_EQ(a.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(w.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(b.status, QpStatus::kOptimal) << n;
    EXPECT_EQ(as_count, 0) << "active set, n " << n;
    EXPECT_EQ(warm_count, 0) << "warm active set, n " << n;
    EXPECT_EQ(ipm_count, 0) << "interior point, n " << n;
  }
}

// Warm starts give the cold solution, whatever the given set, on both dual active-set solvers.
template <class Solver>
class DualWarmStart : public ::testing::Test {};
using DualSolvers = ::testing::Types<DualActiveSetSolver, LeastDistanceSolver>;
TYPED_TEST_SUITE(DualWarmStart, DualSolvers);

TYPED_TEST(DualWarmStart, RightShiftedAndWrongSetsGiveColdSolution) {
  std::mt19937 rng(31);
  int right_iterations = 0, cold_iterations = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 20 + 4 * trial, m = 2 * n;
    const TestQp qp = test::random_feasible_qp(n, m, rng);
    TypeParam solver(n, m);
    Eigen::VectorXd U_cold(n);
    const QpInfo cold = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U_cold);
    ASSERT_EQ(cold.status, QpStatus::kOptimal);
    cold_iterations += cold.iterations;
    const std::vector<std::int8_t> cold_set(solver.working_set().begin(), solver.working_set().end());
    auto warm_solve = [&](const std::vector<std::int8_t>& ws, const char* what) {
      Eigen::VectorXd U(n);
      const QpInfo info = solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, ws);
      EXPECT_EQ(info.status, QpStatus::kOptimal) << what << " trial " << trial;
      EXPECT_LT((U - U_cold).lpNorm<Eigen::Infinity>(), 1e-9 * std::max(1.0, U_cold.lpNorm<Eigen::Infinity>()))
          << what << " trial " << trial;
      return info.iterations;
    };
    right_iterations += warm_solve(cold_set, "right");
    // shifted by a few rows (an MPC shifted by one stage is partly right)
    std::vector<std::int8_t> shifted(m, 0);
    for (int i = 0; i + 3 < m; ++i) shifted[i] = cold_set[i + 3];
    warm_solve(shifted, "shifted");
    // wrong: random sides on random rows, including rows whose side has an infinite bound
    std::vector<std::int8_t> wrong(m);
    std::uniform_int_distribution<int> side(-1, 1);
    for (auto& w : wrong) w = static_cast<std::int8_t>(side(rng));
    warm_solve(wrong, "wrong");
    // every row requested
    warm_solve(std::vector<std::int8_t>(m, kRowAtUpper), "all upper");
  }
  EXPECT_LT(right_iterations * 20, cold_iterations) << "right " << right_iterations << " cold " << cold_iterations;
}

TEST(DualActiveSetWarmStart, WrongSizeIsInvalid) {
  std::mt19937 rng(2);
  const TestQp qp = test::random_feasible_qp(10, 20, rng);
  DualActiveSetSolver solver(10, 20);
  Eigen::VectorXd U(10);
  const std::vector<std::int8_t> ws(19, 0);
  EXPECT_EQ(solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, ws).status, QpStatus::kInvalidInput);
}

TEST(DualActiveSet, ReusedFactorisationGivesSameSolution) {
  std::mt19937 rng(17);
  TestQp qp = test::random_feasible_qp(50, 100, rng);
  QpSettings reuse;
  reuse.reuse_factorization = true;
  DualActiveSetSolver fresh(50, 100), reusing(50, 100, reuse);
  Eigen::VectorXd U1(50), U2(50);
  for (int k = 0; k < 5; ++k) {
    qp.g += Eigen::VectorXd::Constant(50, 0.3 * k);  // same H, new g
    ASSERT_EQ(fresh.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U1).status, QpStatus::kOptimal);
    ASSERT_EQ(reusing.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U2).status, QpStatus::kOptimal);
    EXPECT_LT((U1 - U2).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

}  // namespace
}  // namespace cmpc
