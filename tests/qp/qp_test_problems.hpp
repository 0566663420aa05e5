#pragma once
// Random and hand-made QPs shared by the tests of tests/qp (header only, test code).
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>

namespace cmpc::test {

inline constexpr double kInfBound = std::numeric_limits<double>::infinity();

struct TestQp {
  Eigen::MatrixXd H, C;
  Eigen::VectorXd g, lb, ub;
  int n() const { return static_cast<int>(H.rows()); }
  int m() const { return static_cast<int>(C.rows()); }
};

/// Feasible by construction: a point U_f satisfies every row (C U_f plus slack gives the bounds).
/// Rows are a mix of two-sided, lower-only, upper-only and equality rows; g pulls the
/// unconstrained minimiser far away so that many rows are active at the solution.
inline TestQp random_feasible_qp(int n, int m, std::mt19937& rng, double equality_fraction = 0.1) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  TestQp qp;
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  qp.H = A * A.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.C = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return normal(rng); });
  const Eigen::VectorXd U_f = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
  const Eigen::VectorXd U_far = Eigen::VectorXd::NullaryExpr(n, [&] { return 5.0 * normal(rng); });
  qp.g = -qp.H * U_far;
  const Eigen::VectorXd cu = qp.C * U_f;
  qp.lb.resize(m);
  qp.ub.resize(m);
  for (int i = 0; i < m; ++i) {
    const double kind = uniform(rng);
    const double s1 = uniform(rng) < 0.2 ? 0.0 : uniform(rng), s2 = uniform(rng);
    if (kind < equality_fraction) {
      qp.lb[i] = qp.ub[i] = cu[i];
    } else if (kind < 0.5) {
      qp.lb[i] = cu[i] - s1;
      qp.ub[i] = cu[i] + s2;
    } else if (kind < 0.75) {
      qp.lb[i] = cu[i] - s1;
      qp.ub[i] = kInfBound;
    } else {
      qp.lb[i] = -kInfBound;
      qp.ub[i] = cu[i] + s1;
    }
  }
  return qp;
}

/// A Cheetah-like force QP: `legs` feet of 3 forces (fx, fy, fz), each with 4 friction rows
/// (|fx|, |fy| <= mu fz as -inf <= +-f - mu fz <= 0) and fz in [fz_min, fz_max]; H and g track
/// a desired total force. A swing foot is written as fz in [0, 0]: 6 active rows on 3 variables.
inline TestQp friction_qp(int legs, double mu, double fz_min, double fz_max, int swing_legs) {
  const int n = 3 * legs, m = 5 * legs;
  TestQp qp;
  qp.H = Eigen::MatrixXd::Identity(n, n);
  qp.g = Eigen::VectorXd::Zero(n);
  qp.C = Eigen::MatrixXd::Zero(m, n);
  qp.lb = Eigen::VectorXd::Constant(m, -kInfBound);
  qp.ub = Eigen::VectorXd::Zero(m);
  for (int leg = 0; leg < legs; ++leg) {
    const int v = 3 * leg, r = 5 * leg;
    // want a force pulling sideways and down: friction cone active
    qp.g.segment(v, 3) << -30.0, 20.0, -50.0;
    qp.C(r + 0, v + 0) = 1.0;  qp.C(r + 0, v + 2) = -mu;
    qp.C(r + 1, v + 0) = -1.0; qp.C(r + 1, v + 2) = -mu;
    qp.C(r + 2, v + 1) = 1.0;  qp.C(r + 2, v + 2) = -mu;
    qp.C(r + 3, v + 1) = -1.0; qp.C(r + 3, v + 2) = -mu;
    qp.C(r + 4, v + 2) = 1.0;
    const bool swing = leg < swing_legs;
    qp.lb[r + 4] = swing ? 0.0 : fz_min;
    qp.ub[r + 4] = swing ? 0.0 : fz_max;
  }
  return qp;
}

}  // namespace cmpc::test
