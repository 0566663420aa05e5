// Time-varying dynamics over the horizon (Sec. IV-C, issue 2 §4): one A from the AVERAGE
// reference yaw, B[n] from step n's reference yaw and feet, B[0] from the current state's yaw.
// The reference turns (yaw varies from step to step, and the current yaw is off the reference),
// so a model that took A from x0's yaw, or reused B[0] (or one yaw) for every step, fails here.
#include <gtest/gtest.h>

#include <cmath>

#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/mpc/discretize.hpp"
#include "support/production_config.hpp"

namespace cmpc {
namespace {

constexpr double kX0YawRad = -0.2;        // current yaw, away from the reference's
constexpr double kRefYawStartRad = 0.1;   // reference yaw after step 0
constexpr double kRefYawRateRadPerStep = 0.12;

// A turning trot-like input: the reference yaw grows step by step and the feet (relative to the
// COM, world frame) turn with it and drift, so every step has its own yaw and its own feet.
MpcInput turning_input(const MpcParams& p) {
  MpcInput in;
  in.x0 = make_srbd_state(Vec3(0.02, -0.01, kX0YawRad), Vec3(0, 0, 0.45), Vec3(0, 0, 0.5), Vec3(0.4, 0, 0),
                          p.gravity_mps2);
  for (int i = 0; i < p.horizon; ++i) {
    const double yaw_rad = kRefYawStartRad + kRefYawRateRadPerStep * i;
    in.x_ref[i] = make_srbd_state(Vec3(0, 0, yaw_rad), Vec3(0.012 * (i + 1), 0, 0.45), Vec3(0, 0, 4.0),
                                  Vec3(0.4, 0, 0), p.gravity_mps2);
  }
  for (int n = 0; n < p.horizon; ++n) {
    const double yaw_rad = n == 0 ? kX0YawRad : in.x_ref[n - 1][kTheta + 2];
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double x_m = 0.3 * leg_front_sign(leg) - 0.01 * n, y_m = 0.15 * leg_side_sign(leg);
      in.r_world_m[n][leg] = Vec3(c * x_m - s * y_m, s * x_m + c * y_m, -0.45 + 0.002 * n);
      in.contacts[n][leg] = (leg == 0 || leg == 3) == (n % 2 == 0);
    }
  }
  return in;
}

MpcParams params_k10() {
  return test::production_mpc_params(10, 0.03);
}

double average_reference_yaw(const MpcParams& p, const MpcInput& in) {
  double sum_rad = 0.0;
  for (int i = 0; i < p.horizon; ++i) sum_rad += in.x_ref[i][kTheta + 2];
  return sum_rad / p.horizon;
}

// Step n runs from the state after step n-1 (x_ref[n-1]; x0 for n = 0) with feet r_world_m[n].
double step_yaw(const MpcInput& in, int n) { return n == 0 ? in.x0[kTheta + 2] : in.x_ref[n - 1][kTheta + 2]; }

// B_d[n] by the general ZOH of eq. (25) with the average-yaw A_c and step n's B_c.
InputMat expected_B(const MpcParams& p, const MpcInput& in, int n, double a_yaw_rad, double b_yaw_rad) {
  StateMat a_d;
  InputMat b_d;
  discretize_zoh(srbd_A_continuous(a_yaw_rad), srbd_B_continuous(p.body, b_yaw_rad, in.r_world_m[n]), p.dt_s, a_d,
                 b_d);
  return b_d;
}

TEST(HorizonModel, AUsesTheAverageReferenceYaw) {
  const MpcParams p = params_k10();
  const MpcInput in = turning_input(p);
  HorizonModel model;
  build_horizon_model(p, in, model);
  EXPECT_EQ(model.horizon, p.horizon);
  const double avg_rad = average_reference_yaw(p, in);
  const StateMat expected = discretize_state_matrix(srbd_A_continuous(avg_rad), p.dt_s);
  EXPECT_LT((model.A_d - expected).lpNorm<Eigen::Infinity>(), 1e-15);
  // the alternatives really differ, so the check above can fail
  for (double other_rad : {in.x0[kTheta + 2], in.x_ref[0][kTheta + 2], in.x_ref[p.horizon - 1][kTheta + 2]})
    EXPECT_GT((model.A_d - discretize_state_matrix(srbd_A_continuous(other_rad), p.dt_s)).lpNorm<Eigen::Infinity>(),
              1e-3);
}

TEST(HorizonModel, EachBUsesItsStepsYawAndFeetAndB0TheCurrentYaw) {
  const MpcParams p = params_k10();
  const MpcInput in = turning_input(p);
  HorizonModel model;
  build_horizon_model(p, in, model);
  const double avg_rad = average_reference_yaw(p, in);
  for (int n = 0; n < p.horizon; ++n) {
    const InputMat expected = expected_B(p, in, n, avg_rad, step_yaw(in, n));
    EXPECT_LT((model.B_d[n] - expected).lpNorm<Eigen::Infinity>(), 1e-15 * std::max(1.0, expected.norm()))
        << "step " << n;
    // not B[0] again, not the average yaw, not the next step's yaw, not the previous step's feet
    if (n > 0) {
      EXPECT_GT((model.B_d[n] - model.B_d[0]).lpNorm<Eigen::Infinity>(), 1e-5) << n;
    }
    EXPECT_GT((model.B_d[n] - expected_B(p, in, n, avg_rad, avg_rad)).lpNorm<Eigen::Infinity>(), 1e-5) << n;
    if (n + 1 < p.horizon) {
      EXPECT_GT((model.B_d[n] - expected_B(p, in, n, avg_rad, in.x_ref[n][kTheta + 2])).lpNorm<Eigen::Infinity>(),
                1e-5)
          << n;
    }
  }
  // B[0]: the current state's yaw, not the first reference yaw
  EXPECT_GT((model.B_d[0] - expected_B(p, in, 0, avg_rad, in.x_ref[0][kTheta + 2])).lpNorm<Eigen::Infinity>(), 1e-5);
}

// The MPC predicts with that model: stepping x[n+1] = A x[n] + B[n] f[n] with the expected
// matrices and the MPC's own forces reproduces its predicted states.
TEST(HorizonModel, ConvexMpcPredictsWithTheTimeVaryingModel) {
  const MpcParams p = params_k10();
  const MpcInput in = turning_input(p);
  ConvexMpc mpc(p);
  const MpcOutput& out = mpc.update(in);
  ASSERT_EQ(out.info.status, MpcStatus::kOk) << mpc_status_name(out.info.status);
  const double avg_rad = average_reference_yaw(p, in);
  const StateMat a_d = discretize_state_matrix(srbd_A_continuous(avg_rad), p.dt_s);
  StateVec x = in.x0;
  for (int n = 0; n < p.horizon; ++n) {
    Eigen::Matrix<double, 3 * kNumLegs, 1> f;
    for (int leg = 0; leg < kNumLegs; ++leg) f.segment<3>(3 * leg) = out.forces_world_N[n][leg];
    x = a_d * x + expected_B(p, in, n, avg_rad, step_yaw(in, n)) * f;
    EXPECT_LT((out.states[n] - x).lpNorm<Eigen::Infinity>(), 1e-9 * std::max(1.0, x.lpNorm<Eigen::Infinity>()))
        << "step " << n;
  }
}

}  // namespace
}  // namespace cmpc
