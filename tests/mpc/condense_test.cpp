#include <gtest/gtest.h>

#include <random>

#include "cmpc/mpc/condense.hpp"
#include "cmpc/mpc/discretize.hpp"
#include "support/mpc_problem.hpp"

namespace cmpc {
namespace {

using Fixture = test::MpcProblem;

Fixture random_fixture(int k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Fixture f;
  f.params.horizon = k;
  f.model.horizon = k;
  const double yaw_avg = 0.3;
  f.model.A_d = discretize_state_matrix(srbd_A_continuous(yaw_avg), f.params.dt_s);
  for (int n = 0; n < k; ++n) {
    std::array<Vec3, kNumLegs> r;
    for (int leg = 0; leg < 4; ++leg)
      r[leg] = Vec3(0.3 * leg_front_sign(leg) + 0.05 * u(rng), 0.15 * leg_side_sign(leg), -0.45);
    const StateMat ac = srbd_A_continuous(yaw_avg + 0.1 * n);
    f.model.B_d[n] = input_integrator(ac, f.params.dt_s) * srbd_B_continuous(f.params.body, yaw_avg + 0.1 * n, r);
    for (int leg = 0; leg < 4; ++leg) f.contacts[n][leg] = (u(rng) > -0.3);
    f.x_ref[n] = StateVec::Random();
    f.x_ref[n][kGravity] = -9.8;
  }
  f.x0 = StateVec::Random();
  f.x0[kGravity] = -9.8;
  return f;
}

// Dense B_qp (13k x n) by its definition: block (i, j) = A^(i-j) B_j(stance columns).
Eigen::MatrixXd dense_bqp(const Fixture& f, const VariableLayout& layout) {
  const int k = f.model.horizon;
  Eigen::MatrixXd bqp = Eigen::MatrixXd::Zero(13 * k, layout.num_variables);
  for (int j = 0; j < k; ++j) {
    for (int s = 0; s < layout.num_feet[j]; ++s) {
      Eigen::Matrix<double, 13, 3> g = f.model.B_d[j].middleCols<3>(3 * layout.leg[j][s]);
      for (int i = j; i < k; ++i) {
        bqp.block<13, 3>(13 * i, layout.offset[j] + 3 * s) = g;
        g = f.model.A_d * g;
      }
    }
  }
  return bqp;
}

TEST(Condense, LayoutEliminatesSwingFeet) {
  ContactTable c{};
  c[0] = {true, false, false, true};
  c[1] = {false, false, false, false};
  c[2] = {true, true, true, true};
  VariableLayout layout;
  condense_layout(c, 3, layout);
  EXPECT_EQ(layout.num_variables, 18);
  EXPECT_EQ(layout.offset[1], 6);
  EXPECT_EQ(layout.offset[2], 6);
  EXPECT_EQ(layout.num_feet[1], 0);
  EXPECT_EQ(layout.leg[0][1], 3);
}

TEST(Condense, HessianAndGradientMatchDenseDefinition) {
  for (int k : {1, 5, 10, 16}) {
    Fixture f = random_fixture(k, 100 + k);
    CondenseWorkspace ws;
    CondensedQp qp(k);
    condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, qp);
    const int n = qp.num_variables;
    const Eigen::MatrixXd bqp = dense_bqp(f, qp.layout);
    Eigen::VectorXd lw(13 * k), aqp_x0(13 * k), xref(13 * k);
    StateVec x = f.x0;
    for (int i = 0; i < k; ++i) {
      lw.segment<13>(13 * i) = f.params.weights;
      x = f.model.A_d * x;
      aqp_x0.segment<13>(13 * i) = x;
      xref.segment<13>(13 * i) = f.x_ref[i];
    }
    const Eigen::MatrixXd h = 2.0 * (bqp.transpose() * lw.asDiagonal() * bqp +
                                     f.params.alpha * Eigen::MatrixXd::Identity(n, n));
    const Eigen::VectorXd g = 2.0 * bqp.transpose() * lw.asDiagonal() * (aqp_x0 - xref);
    EXPECT_LT((qp.H.topLeftCorner(n, n) - h).cwiseAbs().maxCoeff(), 1e-12 * (1 + h.cwiseAbs().maxCoeff())) << k;
    EXPECT_LT((qp.g.head(n) - g).cwiseAbs().maxCoeff(), 1e-12 * (1 + g.cwiseAbs().maxCoeff())) << k;
  }
}

TEST(Condense, PredictionMatchesSteppingEq26) {
  std::mt19937 rng(3);
  std::normal_distribution<double> nd(0.0, 100.0);
  for (int k : {4, 10, 16}) {
    Fixture f = random_fixture(k, 7 * k);
    CondenseWorkspace ws;
    CondensedQp qp(k);
    condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, qp);
    const int n = qp.num_variables;
    Eigen::VectorXd U(n);
    for (int i = 0; i < n; ++i) U[i] = nd(rng);
    // Condensed: X = A_qp x0 + B_qp U (eq. 27).
    const Eigen::MatrixXd bqp = dense_bqp(f, qp.layout);
    Eigen::VectorXd X = bqp * U;
    StateVec x = f.x0;
    for (int i = 0; i < k; ++i) {
      x = f.model.A_d * x;
      X.segment<13>(13 * i) += x;
    }
    // One step at a time (eq. 26), with the swing feet's forces zero.
    std::array<StateVec, kMaxHorizon> stepped;
    predict_states(f.model, qp.layout, f.x0, U, stepped);
    StateVec y = f.x0;
    for (int i = 0; i < k; ++i) {
      Eigen::Matrix<double, 12, 1> u_full = Eigen::Matrix<double, 12, 1>::Zero();
      for (int s = 0; s < qp.layout.num_feet[i]; ++s)
        u_full.segment<3>(3 * qp.layout.leg[i][s]) = U.segment<3>(qp.layout.offset[i] + 3 * s);
      y = f.model.A_d * y + f.model.B_d[i] * u_full;
      EXPECT_LT((X.segment<13>(13 * i) - y).cwiseAbs().maxCoeff(), 1e-9) << k << " " << i;
      EXPECT_LT((stepped[i] - y).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(Condense, ForceConstraintRows) {
  Fixture f = random_fixture(3, 1);
  f.contacts[0] = {true, false, false, false};
  f.contacts[1] = {false, false, false, false};
  f.contacts[2] = {false, true, false, false};
  CondenseWorkspace ws;
  CondensedQp qp(3);
  condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, qp);
  ASSERT_EQ(qp.num_variables, 6);
  ASSERT_EQ(qp.num_constraints, 10);
  const double mu = f.params.mu;
  // A force inside the pyramid satisfies every row; one outside violates one.
  auto satisfied = [&](const Eigen::VectorXd& u) {
    const Eigen::VectorXd cu = qp.C.topLeftCorner(10, 6) * u;
    return ((cu.array() >= qp.lb.head(10).array() - 1e-12) && (cu.array() <= qp.ub.head(10).array() + 1e-12)).all();
  };
  Eigen::VectorXd u(6);
  u << 0.5 * mu * 100, -0.5 * mu * 100, 100, 0, 0, 200;
  EXPECT_TRUE(satisfied(u));
  u[0] = 1.01 * mu * 100;
  EXPECT_FALSE(satisfied(u));
  u[0] = 0;
  u[5] = 5.0;  // below f_min
  EXPECT_FALSE(satisfied(u));
  u[5] = 700.0;  // above f_max
  EXPECT_FALSE(satisfied(u));
}

// On a slope the pyramid leans with the ground: its rows are the level pyramid's in the ground's
// frame (t1, t2, n). A force is accepted exactly when its ground-frame components satisfy the
// level rows; level ground (n = z exactly) gives the paper's rows, value for value.
TEST(Condense, ForceConstraintRowsLeanWithTheGround) {
  Fixture f = random_fixture(2, 2);
  f.contacts[0] = {true, true, false, false};
  f.contacts[1] = {false, false, true, false};
  CondenseWorkspace ws;
  CondensedQp level(2), tilted(2);
  condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, level);
  tilted = level;
  const double mu = 0.5;
  force_constraints(f.params, mu, level, Vec3::UnitZ());
  const Vec3 n = Vec3(-0.25, 0.1, 1.0).normalized();  // a 15 deg slope, rising along +x, falling to +y
  force_constraints(f.params, mu, tilted, n);
  const int m = tilted.num_constraints, nv = tilted.num_variables;
  ASSERT_EQ(m, 15);
  ASSERT_EQ(nv, 9);
  // the ground frame by its definition
  const Vec3 t1 = (Vec3::UnitX() - n.x() * n).normalized(), t2 = n.cross(t1);
  EXPECT_NEAR(t1.dot(n), 0.0, 1e-15);
  Eigen::Matrix3d frame;
  frame << t1.transpose(), t2.transpose(), n.transpose();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd U(nv), U_ground(nv);
    for (int foot = 0; foot < 3; ++foot) {
      const Vec3 g(300 * u(rng), 300 * u(rng), 350 + 340 * u(rng));  // ground-frame force
      U_ground.segment<3>(3 * foot) = g;
      U.segment<3>(3 * foot) = frame.transpose() * g;  // world
    }
    auto ok = [&](const CondensedQp& qp, const Eigen::VectorXd& x) {
      const Eigen::VectorXd cu = qp.C.topLeftCorner(m, nv) * x;
      return ((cu.array() >= qp.lb.head(m).array() - 1e-9) && (cu.array() <= qp.ub.head(m).array() + 1e-9)).all();
    };
    const bool accepted = ok(tilted, U);
    EXPECT_EQ(accepted, ok(level, U_ground)) << "trial " << trial;
    (accepted ? inside : outside)++;
    // the compressed rows are the same matrix
    Eigen::VectorXd cu = Eigen::VectorXd::Zero(m);
    const CompressedRowsView v = tilted.C_rows.view();
    ASSERT_EQ(v.rows, m);
    for (int i = 0; i < m; ++i)
      for (int t = v.row_start[i]; t < v.row_start[i + 1]; ++t) cu[i] += v.value[t] * U[v.col[t]];
    EXPECT_LT((cu - tilted.C.topLeftCorner(m, nv) * U).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_GT(inside, 10);
  EXPECT_GT(outside, 10);
  // a vertical force that holds the robot still is inside (15 deg < atan 0.5)
  Eigen::VectorXd still = Eigen::VectorXd::Zero(nv);
  for (int foot = 0; foot < 3; ++foot) still[3 * foot + 2] = 150.0;
  const Eigen::VectorXd cs = tilted.C.topLeftCorner(m, nv) * still;
  EXPECT_TRUE(((cs.array() >= tilted.lb.head(m).array()) && (cs.array() <= tilted.ub.head(m).array())).all());
  // level: at most two nonzeros a row, and exactly the rows of condense()
  CondensedQp again(2);
  condense(f.params, f.model, f.contacts, f.x0, f.x_ref, ws, again);
  force_constraints(f.params, mu, again);
  EXPECT_EQ(again.C.topLeftCorner(m, nv), level.C.topLeftCorner(m, nv));
  EXPECT_EQ(level.C_rows.view().row_start[m], 1 * 3 + 2 * 4 * 3);
}

}  // namespace
}  // namespace cmpc
