#include <gtest/gtest.h>

#include "cmpc/plan/footholds.hpp"
#include "cmpc/plan/mpc_problem.hpp"
#include "cmpc/plan/reference.hpp"

namespace cmpc {
namespace {

TEST(Reference, IntegratesYawAndPositionFromTheCurrentState) {
  BodyState now;
  now.p_world_m = Vec3(1.0, 2.0, 0.4);
  now.rpy_rad = Vec3(0.1, -0.05, M_PI / 2);
  BodyMotionCommand cmd;
  cmd.v_heading_mps = Vec3(1.0, 0.0, 0.0);
  cmd.z_world_m = 0.45;
  std::array<StateVec, kMaxHorizon> x;
  reference_trajectory(now, cmd, 10, 0.03, 9.8, x);
  // Facing +y: forward 1 m/s moves +y by 0.3 m over the horizon.
  EXPECT_NEAR(x[9][kPos + 1], 2.3, 1e-12);
  EXPECT_NEAR(x[9][kPos + 0], 1.0, 1e-12);
  EXPECT_NEAR(x[9][kVel + 1], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(x[3][kTheta + 0], 0.0);  // roll and pitch references are zero
  EXPECT_DOUBLE_EQ(x[3][kPos + 2], 0.45);
  EXPECT_DOUBLE_EQ(x[3][kGravity], -9.8);
  cmd.v_heading_mps.setZero();
  cmd.yaw_rate_radps = 1.0;
  reference_trajectory(now, cmd, 10, 0.03, 9.8, x);
  EXPECT_NEAR(x[9][kTheta + 2], M_PI / 2 + 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(x[9][kOmega + 2], 1.0);
}

TEST(Footholds, Eq33AtCommandedSpeed) {
  FootholdParams p;
  FootholdInput in;
  in.p_hip_world_at_touchdown_m = Vec3(1.0, -0.15, 0.45);
  in.v_com_world_mps = Vec3(1.0, 0.0, 0.0);
  in.v_cmd_world_mps = Vec3(1.0, 0.0, 0.0);
  in.stance_duration_s = 0.165;
  in.ground_z_m = 0.02;
  const Vec3 f = foothold(p, in);
  EXPECT_NEAR(f.x(), 1.0 + 1.0 * 0.165 / 2, 1e-12);  // p_ref + v dt / 2
  EXPECT_NEAR(f.y(), -0.15, 1e-12);
  EXPECT_DOUBLE_EQ(f.z(), 0.02);
}

TEST(Footholds, VelocityErrorAndTurningTerms) {
  FootholdParams p;
  p.velocity_feedback_gain_s = 0.1;
  FootholdInput in;
  in.p_hip_world_at_touchdown_m = Vec3::Zero();
  in.v_com_world_mps = Vec3(0.5, 0.0, 0.0);
  in.v_cmd_world_mps = Vec3(0.0, 0.0, 0.0);
  in.stance_duration_s = 0.0;
  EXPECT_NEAR(foothold(p, in).x(), 0.05, 1e-12);  // faster than commanded: step further out
  in.v_cmd_world_mps = in.v_com_world_mps;
  in.yaw_rate_cmd_radps = 1.0;  // turning left while moving forward: step outward to the right
  EXPECT_LT(foothold(p, in).y(), 0.0);
  p.centripetal_gain = 0.0;
  EXPECT_DOUBLE_EQ(foothold(p, in).y(), 0.0);
  in.v_com_world_mps = Vec3(10, 0, 0);
  in.stance_duration_s = 1.0;
  EXPECT_NEAR(foothold(p, in).head<2>().norm(), p.max_step_from_hip_m, 1e-12);  // clamped
}

}  // namespace
}  // namespace cmpc

#include "cmpc/config/controller_file.hpp"
#include "cmpc/plan/mpc_problem.hpp"

namespace cmpc {
namespace {

TEST(Footholds, PlannedFromARequestOntoTheGroundPlane) {
  GaitParams trot;
  trot.id = GaitId::kTrot;
  trot.period_s = 0.33;
  trot.horizon_steps = 12;
  trot.offsets = {0.0, 0.5, 0.5, 0.0};
  trot.stance_fractions = {0.5, 0.5, 0.5, 0.5};
  FootholdRequest request;
  request.phase = 0.25;
  request.nominal_feet_body_m = {Vec3(0.3, -0.15, -0.45), Vec3(0.3, 0.15, -0.45), Vec3(-0.3, -0.15, -0.45),
                                 Vec3(-0.3, 0.15, -0.45)};
  request.body.p_world_m = Vec3(1.0, 0.0, 0.5);
  request.ground_z_m = 0.1;
  request.ground_slope = 0.2;
  FootholdParams params;
  std::array<Vec3, kNumLegs> footholds;
  plan_footholds(trot, params, request, footholds);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // standing still: under the hips, on z = ground_z + slope dx
    EXPECT_NEAR(footholds[leg].x(), 1.0 + request.nominal_feet_body_m[leg].x(), 1e-12) << leg;
    EXPECT_NEAR(footholds[leg].y(), request.nominal_feet_body_m[leg].y(), 1e-12) << leg;
    EXPECT_NEAR(footholds[leg].z(), 0.1 + 0.2 * request.nominal_feet_body_m[leg].x(), 1e-12) << leg;
  }
  // moving forward: every foothold moves ahead of the hip
  request.command.v_heading_mps = Vec3(1.0, 0.0, 0.0);
  request.body.v_world_mps = Vec3(1.0, 0.0, 0.0);
  plan_footholds(trot, params, request, footholds);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_GT(footholds[leg].x(), 1.0 + request.nominal_feet_body_m[leg].x()) << leg;
}

TEST(FlightReference, PronkFollowsTheSymmetricBallisticArc) {
  const GaitTable gaits = load_gait_table(std::string(CMPC_SOURCE_DIR) + "/config/gaits.yaml");
  const GaitParams& pronk = gaits[static_cast<int>(GaitId::kPronk)];
  BodyState now;
  now.p_world_m = Vec3(0, 0, 0.45);
  BodyMotionCommand cmd;
  cmd.z_world_m = 0.45;
  const int k = pronk.horizon_steps;
  const double dt = pronk.mpc_dt_s(), g = 9.8;
  std::array<StateVec, kMaxHorizon> x;
  reference_trajectory(now, cmd, k, dt, g, x);
  ballistic_flight_reference(pronk, 0.0, k, dt, g, x);
  // Stance 150 ms, then 350 ms of flight: the apex g T^2 / 8 = 15 cm above take-off.
  double z_max = 0;
  for (int i = 0; i < k; ++i) z_max = std::max(z_max, x[i][kPos + 2]);
  EXPECT_NEAR(z_max - 0.45, g * 0.35 * 0.35 / 8, 0.005);
  // Take-off speed g T / 2 at the end of the stance.
  const int takeoff = static_cast<int>(std::floor(0.15 / dt)) - 1;  // the last state at or before take-off
  EXPECT_NEAR(x[takeoff][kVel + 2], g * 0.35 / 2, 0.05);
  // Gaits without a flight phase are untouched.
  const GaitParams& trot = gaits[static_cast<int>(GaitId::kTrot)];
  reference_trajectory(now, cmd, 10, trot.mpc_dt_s(), g, x);
  ballistic_flight_reference(trot, 0.3, 10, trot.mpc_dt_s(), g, x);
  for (int i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(x[i][kPos + 2], 0.45);
    EXPECT_DOUBLE_EQ(x[i][kVel + 2], 0.0);
  }
}

}  // namespace
}  // namespace cmpc
