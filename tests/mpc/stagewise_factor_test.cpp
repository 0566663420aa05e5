// The stage-wise Riccati factor of the condensed Hessian (src/cmpc/mpc/stagewise_factor.hpp)
// against the dense definition: H x from the data equals the condensed H (eq. 31) times x, the
// factor's L satisfies L^-1 H L^-T = I, the restricted lower solve equals the full one, and
// L^-T is the transpose of L^-1; on random stance patterns (1-4 feet, whole swing steps) and
// every horizon 1..32.
#include <gtest/gtest.h>

#include <random>

#include "cmpc/mpc/condense.hpp"
#include "cmpc/mpc/discretize.hpp"
#include "cmpc/mpc/stagewise_factor.hpp"
#include "support/mpc_problem.hpp"

namespace cmpc {
namespace {

using Problem = test::MpcProblem;

// Random feet, a per-step yaw (B_d varies), a random stance pattern: each foot in stance with
// probability `stance`, so some steps have 1-3 feet and some none.
Problem random_problem(int k, unsigned seed, double stance) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Problem f;
  f.params.horizon = k;
  f.params.dt_s = 0.3 / k;
  f.model.horizon = k;
  const double yaw_avg = 0.5 * u(rng);
  f.model.A_d = discretize_state_matrix(srbd_A_continuous(yaw_avg), f.params.dt_s);
  for (int n = 0; n < k; ++n) {
    std::array<Vec3, kNumLegs> r;
    for (int leg = 0; leg < 4; ++leg)
      r[leg] = Vec3(0.3 * leg_front_sign(leg) + 0.05 * u(rng), 0.15 * leg_side_sign(leg) + 0.03 * u(rng),
                    -0.45 + 0.02 * u(rng));
    const double yaw = yaw_avg + 0.05 * n;
    f.model.B_d[n] = input_integrator(srbd_A_continuous(yaw), f.params.dt_s) * srbd_B_continuous(f.params.body, yaw, r);
    for (int leg = 0; leg < 4; ++leg) f.contacts[n][leg] = 0.5 + 0.5 * u(rng) < stance;
    f.x_ref[n] = StateVec::Random();
    f.x_ref[n][kGravity] = -9.8;
  }
  f.contacts[0][0] = true;  // at least one variable
  f.x0 = StateVec::Random();
  f.x0[kGravity] = -9.8;
  return f;
}

TEST(StagewiseFactor, MatchesTheCondensedHessianAtEveryHorizon) {
  int checked = 0;
  for (int k = 1; k <= kMaxHorizon; ++k) {
    for (double stance : {0.3, 0.6, 1.0}) {
      Problem f = random_problem(k, 1000 * k + static_cast<unsigned>(10 * stance), stance);
      CondenseWorkspace ws;
      CondensedQp qp(k);
      condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, qp);
      const int n = qp.num_variables;
      const Eigen::MatrixXd H = qp.H.topLeftCorner(n, n);
      StagewiseFactor factor;
      ASSERT_TRUE(factor.factorize(f.params, f.model, qp.layout, ws)) << k;
      ASSERT_EQ(factor.size(), n);
      const double h_scale = H.cwiseAbs().maxCoeff();
      // (S3): H x from the data
      const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
      Eigen::VectorXd hx(n);
      factor.multiply(x, hx);
      EXPECT_LT((hx - H * x).lpNorm<Eigen::Infinity>(), 1e-11 * h_scale * x.lpNorm<1>()) << k;
      // (S2) column by column: Linv = L^-1, restricted to the column's own support
      Eigen::MatrixXd Linv = Eigen::MatrixXd::Zero(n, n);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e[j] = 1.0;
        const IndexRange r = factor.lower_solve(e, {j, j + 1});
        ASSERT_LE(r.end, n);
        EXPECT_GT(r.end, j);
        EXPECT_TRUE(e.tail(n - r.end).isZero()) << "nonzero outside the reported range, k " << k;
        Eigen::VectorXd full = Eigen::VectorXd::Zero(n);
        full[j] = 1.0;
        factor.lower_solve(full, {0, n});
        EXPECT_EQ(e, full) << "restricted and full lower solve differ, k " << k;
        Linv.col(j) = e;
      }
      // L^-1 H L^-T = I: the factor is a square root of the condensed H
      const Eigen::MatrixXd I = Linv * H * Linv.transpose();
      EXPECT_LT((I - Eigen::MatrixXd::Identity(n, n)).lpNorm<Eigen::Infinity>(), 1e-8) << k << " " << stance;
      // (S1) is the transpose of (S2)
      Eigen::VectorXd v = Eigen::VectorXd::Random(n);
      const Eigen::VectorXd expected = Linv.transpose() * v;
      factor.upper_solve(v);
      EXPECT_LT((v - expected).lpNorm<Eigen::Infinity>(), 1e-9 * (1 + expected.lpNorm<Eigen::Infinity>())) << k;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * kMaxHorizon);
}

// A D_i that is not positive definite (alpha = 0 and a foot whose force the weights do not see)
// is reported, not factorised into NaNs.
TEST(StagewiseFactor, ReportsASingularStep) {
  Problem f = random_problem(4, 3, 1.0);
  f.params.alpha = 0.0;
  f.params.weights.setZero();
  CondenseWorkspace ws;
  CondensedQp qp(4);
  condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, qp);
  StagewiseFactor factor;
  EXPECT_FALSE(factor.factorize(f.params, f.model, qp.layout, ws));
}

}  // namespace
}  // namespace cmpc
