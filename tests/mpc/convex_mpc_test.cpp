#include <gtest/gtest.h>

#include "cmpc/math/rotation.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/plan/reference.hpp"
#include "support/production_config.hpp"

namespace cmpc {
namespace {

constexpr double kHeight = 0.45;

MpcParams params10() {
  return test::production_mpc_params(10, 0.03);
}

// A robot standing still at the reference, feet under the hips.
MpcInput standing_input(const MpcParams& p, const Vec3& rpy = Vec3::Zero()) {
  MpcInput in;
  BodyState now;
  now.p_world_m = Vec3(0, 0, kHeight);
  now.rpy_rad = rpy;
  in.x0 = make_srbd_state(rpy, now.p_world_m, Vec3::Zero(), Vec3::Zero(), p.gravity_mps2);
  BodyMotionCommand cmd;
  cmd.z_world_m = kHeight;
  BodyState level = now;
  level.rpy_rad = Vec3(0, 0, rpy.z());
  reference_trajectory(level, cmd, p.horizon, p.dt_s, p.gravity_mps2, in.x_ref);
  for (int n = 0; n < p.horizon; ++n)
    for (int leg = 0; leg < 4; ++leg) {
      in.contacts[n][leg] = true;
      in.r_world_m[n][leg] = Vec3(0.3 * leg_front_sign(leg), 0.15 * leg_side_sign(leg), -kHeight);
    }
  return in;
}

void expect_feasible_forces(const MpcParams& p, const MpcOutput& out, const ContactTable& c) {
  for (int n = 0; n < p.horizon; ++n)
    for (int leg = 0; leg < 4; ++leg) {
      const Vec3& f = out.forces_world_N[n][leg];
      if (!c[n][leg]) {
        EXPECT_EQ(f.norm(), 0.0);
        continue;
      }
      EXPECT_GE(f.z(), p.f_min_N - 1e-6);
      EXPECT_LE(f.z(), p.f_max_N + 1e-6);
      EXPECT_LE(std::abs(f.x()), p.mu * f.z() + 1e-6);
      EXPECT_LE(std::abs(f.y()), p.mu * f.z() + 1e-6);
    }
}

TEST(ConvexMpc, StandingLevelSharesWeightEvenly) {
  const MpcParams p = params10();
  ConvexMpc mpc(p);
  const MpcInput in = standing_input(p);
  const MpcOutput& out = mpc.update(in);
  ASSERT_EQ(out.info.status, MpcStatus::kOk) << mpc_status_name(out.info.status);
  EXPECT_EQ(out.info.variables, 120);
  EXPECT_EQ(out.info.constraints, 200);
  double fz = 0;
  for (const Vec3& f : out.f_world_N) fz += f.z();
  const double mg = p.body.mass_kg * p.gravity_mps2;
  EXPECT_NEAR(fz, mg, 0.02 * mg);  // within the weight trade-off of alpha
  for (const Vec3& f : out.f_world_N) {
    EXPECT_NEAR(f.z(), mg / 4, 0.02 * mg);
    EXPECT_LT(std::abs(f.x()) + std::abs(f.y()), 1.0);
  }
  expect_feasible_forces(p, out, in.contacts);
  // The predicted height stays at the reference.
  EXPECT_NEAR(out.states[p.horizon - 1][kPos + 2], kHeight, 5e-3);
}

TEST(ConvexMpc, TrotPhaseUsesOnlyTheStanceFeet) {
  const MpcParams p = params10();
  ConvexMpc mpc(p);
  MpcInput in = standing_input(p);
  for (int n = 0; n < p.horizon; ++n) {
    const bool first_pair = n < 5;
    in.contacts[n] = {first_pair, !first_pair, !first_pair, first_pair};
  }
  const MpcOutput& out = mpc.update(in);
  ASSERT_EQ(out.info.status, MpcStatus::kOk);
  EXPECT_EQ(out.info.variables, 60);
  EXPECT_EQ(out.f_world_N[1].norm(), 0.0);
  EXPECT_EQ(out.f_world_N[2].norm(), 0.0);
  const double mg = p.body.mass_kg * p.gravity_mps2;
  EXPECT_NEAR(out.f_world_N[0].z() + out.f_world_N[3].z(), mg, 0.1 * mg);
  expect_feasible_forces(p, out, in.contacts);
}

TEST(ConvexMpc, RollTiltGetsARestoringMoment) {
  const MpcParams p = params10();
  ConvexMpc mpc(p);
  const double roll = 5.0 * M_PI / 180.0;  // left side up
  const MpcInput in = standing_input(p, Vec3(roll, 0, 0));
  const MpcOutput& out = mpc.update(in);
  ASSERT_EQ(out.info.status, MpcStatus::kOk);
  Vec3 moment = Vec3::Zero();
  for (int leg = 0; leg < 4; ++leg) moment += in.r_world_m[0][leg].cross(out.f_world_N[leg]);
  EXPECT_LT(moment.x(), -1.0);  // negative roll moment brings the left side down
  // More force on the right (low) side.
  EXPECT_GT(out.f_world_N[0].z() + out.f_world_N[2].z(), out.f_world_N[1].z() + out.f_world_N[3].z());
  expect_feasible_forces(p, out, in.contacts);
}

TEST(ConvexMpc, AllFeetInTheAirGivesZeroForcesAndAClearStatus) {
  const MpcParams p = params10();
  ConvexMpc mpc(p);
  MpcInput in = standing_input(p);
  for (int n = 0; n < p.horizon; ++n) in.contacts[n] = {false, false, false, false};
  const MpcOutput& out = mpc.update(in);
  EXPECT_EQ(out.info.status, MpcStatus::kNoStanceFeet);
  EXPECT_EQ(out.info.variables, 0);
  for (const Vec3& f : out.f_world_N) EXPECT_EQ(f.norm(), 0.0);
  // The ballistic prediction falls.
  EXPECT_LT(out.states[p.horizon - 1][kPos + 2], kHeight - 0.3);
}

TEST(ConvexMpc, NanStateIsRejected) {
  const MpcParams p = params10();
  ConvexMpc mpc(p);
  MpcInput in = standing_input(p);
  in.x0[kVel] = std::numeric_limits<double>::quiet_NaN();
  const MpcOutput& out = mpc.update(in);
  EXPECT_EQ(out.info.status, MpcStatus::kInvalidInput);
  for (const Vec3& f : out.f_world_N) EXPECT_EQ(f.norm(), 0.0);
}

TEST(ConvexMpc, InvalidParametersNameTheParameter) {
  auto message = [](MpcParams p) {
    try {
      ConvexMpc mpc(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  MpcParams p = params10();
  p.body.mass_kg = 0;
  EXPECT_NE(message(p).find("mass_kg"), std::string::npos);
  p = params10();
  p.mu = -1;
  EXPECT_NE(message(p).find("mu"), std::string::npos);
  p = params10();
  p.horizon = 0;
  EXPECT_NE(message(p).find("horizon"), std::string::npos);
  p = params10();
  p.f_min_N = 700;
  EXPECT_NE(message(p).find("f_max_N"), std::string::npos);
  p = params10();
  p.alpha = 0;
  EXPECT_NE(message(p).find("alpha"), std::string::npos);
}

TEST(ConvexMpc, WarmStartGivesTheColdSolution) {
  const MpcParams p = params10();
  MpcParams cold_params = p;
  cold_params.warm_start = false;
  ConvexMpc warm(p), cold(cold_params);
  MpcInput in = standing_input(p, Vec3(0.05, -0.03, 0.2));
  in.x0[kVel] = 0.5;
  for (int it = 0; it < 5; ++it) {
    in.x0[kVel + 1] = 0.1 * it;
    const MpcOutput& a = warm.update(in);
    const MpcOutput& b = cold.update(in);
    ASSERT_EQ(a.info.status, MpcStatus::kOk);
    ASSERT_EQ(b.info.status, MpcStatus::kOk);
    const int n = a.info.variables;
    EXPECT_LT((warm.last_solution().head(n) - cold.last_solution().head(n)).cwiseAbs().maxCoeff(), 1e-6);
  }
}

}  // namespace
}  // namespace cmpc
