#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "cmpc/math/rotation.hpp"
#include "cmpc/mpc/discretize.hpp"
#include "cmpc/mpc/srbd_model.hpp"

namespace cmpc {
namespace {

std::array<Vec3, kNumLegs> sample_feet() {
  return {Vec3(0.3, -0.15, -0.45), Vec3(0.3, 0.15, -0.45), Vec3(-0.3, -0.15, -0.45), Vec3(-0.3, 0.15, -0.45)};
}

TEST(SrbdModel, AcEntriesByHand) {
  const double yaw = 0.5;
  const StateMat a = srbd_A_continuous(yaw);
  // Theta_dot = Rz^T omega: roll rate = cos(yaw) wx + sin(yaw) wy, pitch rate = -sin wx + cos wy.
  EXPECT_DOUBLE_EQ(a(kTheta + 0, kOmega + 0), std::cos(yaw));
  EXPECT_DOUBLE_EQ(a(kTheta + 0, kOmega + 1), std::sin(yaw));
  EXPECT_DOUBLE_EQ(a(kTheta + 1, kOmega + 0), -std::sin(yaw));
  EXPECT_DOUBLE_EQ(a(kTheta + 1, kOmega + 1), std::cos(yaw));
  EXPECT_DOUBLE_EQ(a(kTheta + 2, kOmega + 2), 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(a(kPos + i, kVel + i), 1.0);
  EXPECT_DOUBLE_EQ(a(kVel + 2, kGravity), 1.0);
  // Exactly 5 (Rz^T: cos, sin, -sin, cos, 1) + 3 (p_dot = pdot) + 1 (pddot_z = g) = 9 non-zero entries.
  EXPECT_EQ((a.array() != 0.0).count(), 9);
  EXPECT_TRUE((a * a * a).isZero(0.0));  // nilpotent: the finite ZOH series is exact
}

TEST(SrbdModel, BcEntriesByHand) {
  SrbdBody body;
  body.mass_kg = 40.0;
  body.inertia_body_kgm2 = Vec3(0.5, 2.0, 2.5).asDiagonal();
  const auto r = sample_feet();
  const InputMat b = srbd_B_continuous(body, 0.0, r);
  // yaw 0: I_hat = I_body. Foot 1 (front left) at (0.3, 0.15, -0.45); a unit fz gives the moment
  // r x e_z = (ry, -rx, 0) = (0.15, -0.3, 0), so omega_dot = (0.15/0.5, -0.3/2.0, 0).
  EXPECT_NEAR(b(kOmega + 0, 3 * 1 + 2), 0.15 / 0.5, 1e-15);
  EXPECT_NEAR(b(kOmega + 1, 3 * 1 + 2), -0.3 / 2.0, 1e-15);
  EXPECT_NEAR(b(kOmega + 2, 3 * 1 + 2), 0.0, 1e-15);
  // A unit fx at that foot: r x e_x = (0, rz, -ry) = (0, -0.45, -0.15).
  EXPECT_NEAR(b(kOmega + 1, 3 * 1 + 0), -0.45 / 2.0, 1e-15);
  EXPECT_NEAR(b(kOmega + 2, 3 * 1 + 0), -0.15 / 2.5, 1e-15);
  for (int leg = 0; leg < 4; ++leg)
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(b(kVel + i, 3 * leg + i), 1.0 / 40.0);
  EXPECT_TRUE(b.topRows(6).isZero(0.0));
  EXPECT_TRUE(b.row(kGravity).isZero(0.0));
}

TEST(SrbdModel, BcRotatesInertiaWithYaw) {
  SrbdBody body;
  const auto r = sample_feet();
  const double yaw = 1.1;
  const InputMat b = srbd_B_continuous(body, yaw, r);
  const Mat3 inv = (rot_z(yaw) * body.inertia_body_kgm2 * rot_z(yaw).transpose()).inverse();
  EXPECT_LT((b.block<3, 3>(kOmega, 6) - inv * skew(r[2])).norm(), 1e-12);
}

TEST(Discretize, MatchesGeneralMatrixExponential) {
  SrbdBody body;
  for (double yaw : {0.0, 0.7, -2.4}) {
    for (double dt : {0.001, 0.03, 0.05}) {
      const StateMat ac = srbd_A_continuous(yaw);
      const InputMat bc = srbd_B_continuous(body, yaw, sample_feet());
      StateMat ad;
      InputMat bd;
      discretize_zoh(ac, bc, dt, ad, bd);
      Eigen::Matrix<double, 25, 25> m = Eigen::Matrix<double, 25, 25>::Zero();
      m.topLeftCorner<13, 13>() = ac * dt;
      m.topRightCorner<13, 12>() = bc * dt;
      const Eigen::Matrix<double, 25, 25> e = m.exp();
      EXPECT_LT((e.topLeftCorner<13, 13>() - ad).cwiseAbs().maxCoeff(), 1e-12) << yaw << " " << dt;
      EXPECT_LT((e.topRightCorner<13, 12>() - bd).cwiseAbs().maxCoeff(), 1e-12) << yaw << " " << dt;
    }
  }
}

TEST(Discretize, FreeFallOverOneStep) {
  // x = [.., p, .., v, g]: with no force, p_z(dt) = p_z + v_z dt + g dt^2 / 2 exactly.
  const StateMat ad = discretize_state_matrix(srbd_A_continuous(0.0), 0.1);
  StateVec x = StateVec::Zero();
  x[kPos + 2] = 1.0;
  x[kVel + 2] = 2.0;
  x[kGravity] = -9.8;
  const StateVec y = ad * x;
  EXPECT_NEAR(y[kPos + 2], 1.0 + 0.2 - 0.5 * 9.8 * 0.01, 1e-14);
  EXPECT_NEAR(y[kVel + 2], 2.0 - 0.98, 1e-14);
}

}  // namespace
}  // namespace cmpc
