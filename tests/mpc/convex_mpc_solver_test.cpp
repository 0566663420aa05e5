// The MPC update with each QP backend: no heap allocation inside update(), and the default
// (least-distance) solver gives the previous solver's forces to 1e-6 on random MPC problems.
#include <gtest/gtest.h>

#include <random>

#include "support/allocation_counter.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/plan/reference.hpp"
#include "support/production_config.hpp"

namespace cmpc {
namespace {

constexpr double kHeight = 0.45;

// A random but plausible update: body near the reference, feet near the hips, a random contact
// table (each foot in stance for a random window, sometimes all four, sometimes none for a step).
MpcInput random_input(const MpcParams& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MpcInput in;
  BodyState now;
  now.p_world_m = Vec3(0.05 * u(rng), 0.05 * u(rng), kHeight + 0.03 * u(rng));
  now.rpy_rad = Vec3(0.08 * u(rng), 0.08 * u(rng), 0.5 * u(rng));
  now.v_world_mps = Vec3(1.5 * u(rng), 0.5 * u(rng), 0.2 * u(rng));
  now.omega_world_radps = Vec3(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
  in.x0 = make_srbd_state(now.rpy_rad, now.p_world_m, now.omega_world_radps, now.v_world_mps, p.gravity_mps2);
  BodyMotionCommand cmd;
  cmd.z_world_m = kHeight;
  cmd.v_heading_mps = Vec3(1.5 * u(rng), 0.3 * u(rng), 0.0);
  cmd.yaw_rate_radps = 0.5 * u(rng);
  BodyState level = now;
  level.rpy_rad = Vec3(0, 0, now.rpy_rad.z());
  reference_trajectory(level, cmd, p.horizon, p.dt_s, p.gravity_mps2, in.x_ref);
  const int pattern = static_cast<int>(4.0 * (0.5 + 0.5 * u(rng)));
  for (int n = 0; n < p.horizon; ++n)
    for (int leg = 0; leg < 4; ++leg) {
      bool stance = true;
      if (pattern == 1) stance = ((leg == 0 || leg == 3) == (n < p.horizon / 2));  // trot
      if (pattern == 2) stance = (leg < 2) == ((n / 3) % 2 == 0);                  // bound-like
      if (pattern == 3) stance = u(rng) > -0.2;                                    // random
      in.contacts[n][leg] = stance;
      in.r_world_m[n][leg] = Vec3(0.3 * leg_front_sign(leg) + 0.05 * u(rng),
                                  0.15 * leg_side_sign(leg) + 0.03 * u(rng), -kHeight + 0.02 * u(rng));
    }
  return in;
}

MpcParams params_with(QpSolverKind kind, int horizon) {
  MpcParams p = test::production_mpc_params(horizon, 0.3 / horizon);
  p.solver = kind;
  return p;
}

TEST(ConvexMpcSolvers, UpdateDoesNotAllocate) {
  for (QpSolverKind kind : {QpSolverKind::kLeastDistance, QpSolverKind::kDualActiveSet}) {
    for (int horizon : {10, 16}) {
      const MpcParams p = params_with(kind, horizon);
      ConvexMpc mpc(p);
      std::mt19937 rng(3);
      std::vector<MpcInput> inputs;
      for (int i = 0; i < 20; ++i) inputs.push_back(random_input(p, rng));
      long allocations = 0, mallocs = 0;
      int ok = 0;
      {
        test::AllocationCounter counter;
        for (const MpcInput& in : inputs) ok += mpc.update(in).info.status == MpcStatus::kOk;
        allocations = counter.count();
        mallocs = counter.malloc_count();
      }
      EXPECT_EQ(allocations, 0) << "solver " << static_cast<int>(kind) << " horizon " << horizon;
      EXPECT_EQ(mallocs, 0) << "solver " << static_cast<int>(kind) << " horizon " << horizon;
      EXPECT_GE(ok, 18);
    }
  }
}

// The fault-injection hook makes a real infeasible QP: every backend reports kInfeasible (not an
// iteration limit), the forces are zero, and the next update is back to normal.
TEST(ConvexMpcSolvers, ForcedInfeasibleQpIsReportedByEverySolver) {
  for (QpSolverKind kind : {QpSolverKind::kLeastDistance, QpSolverKind::kDualActiveSet, QpSolverKind::kInteriorPoint}) {
    const MpcParams p = params_with(kind, 10);
    ConvexMpc mpc(p);
    std::mt19937 rng(5);
    int checked = 0;
    for (int i = 0; i < 10; ++i) {
      const MpcInput in = random_input(p, rng);
      if (mpc.update(in).info.status != MpcStatus::kOk) continue;  // warm: the hook meets a warm start
      mpc.make_next_qp_infeasible();
      const MpcSolveInfo bad = mpc.update(in).info;
      EXPECT_EQ(bad.status, MpcStatus::kQpFailed) << qp_solver_name(kind);
      EXPECT_EQ(bad.qp_status, QpStatus::kInfeasible) << qp_solver_name(kind);
      for (const Vec3& f : mpc.last_output().f_world_N) EXPECT_TRUE(f.isZero());
      EXPECT_EQ(mpc.update(in).info.status, MpcStatus::kOk) << qp_solver_name(kind) << ": the hook is one-shot";
      ++checked;
    }
    EXPECT_GE(checked, 5) << qp_solver_name(kind);
  }
}

TEST(ConvexMpcSolvers, LeastDistanceGivesThePreviousSolversForces) {
  int active_total = 0;
  for (int horizon : {5, 10, 16}) {
    ConvexMpc ldp(params_with(QpSolverKind::kLeastDistance, horizon));
    ConvexMpc previous(params_with(QpSolverKind::kDualActiveSet, horizon));
    std::mt19937 rng(100 + horizon);
    for (int i = 0; i < 60; ++i) {
      const MpcInput in = random_input(ldp.params(), rng);
      const MpcOutput& a = ldp.update(in);
      const MpcOutput& b = previous.update(in);
      ASSERT_EQ(a.info.status, b.info.status) << horizon << " " << i;
      if (a.info.status != MpcStatus::kOk) continue;
      const int n = a.info.variables;
      const Eigen::VectorXd& Ua = ldp.last_solution();
      const Eigen::VectorXd& Ub = previous.last_solution();
      const double scale = std::max(1.0, Ub.head(n).lpNorm<Eigen::Infinity>());
      EXPECT_LT((Ua.head(n) - Ub.head(n)).lpNorm<Eigen::Infinity>(), 1e-6 * scale) << horizon << " " << i;
      active_total += a.info.active_constraints;
    }
  }
  EXPECT_GT(active_total, 0);  // some of the problems have active force limits
}

}  // namespace
}  // namespace cmpc
