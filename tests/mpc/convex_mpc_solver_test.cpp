// The MPC update with each QP backend and each QP form (condensed, stage-wise): no heap
// allocation inside update(); the default (least-distance) solver gives the previous solver's
// forces to 1e-6 on random MPC problems, and the stage-wise form the condensed form's to 1e-8
// at every horizon 1..32, well conditioned and not.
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
  MpcParams p = test::production_mpc_params(horizon, std::min(0.1, 0.3 / horizon));
  p.solver = kind;
  return p;
}

struct Form {
  QpSolverKind kind;
  QpStructure structure;
};

TEST(ConvexMpcSolvers, UpdateDoesNotAllocate) {
  const Form forms[] = {{QpSolverKind::kLeastDistance, QpStructure::kCondensed},
                        {QpSolverKind::kLeastDistance, QpStructure::kStagewise},
                        {QpSolverKind::kLeastDistance, QpStructure::kAuto},
                        {QpSolverKind::kDualActiveSet, QpStructure::kCondensed}};
  for (const Form& form : forms) {
    for (int horizon : {10, 16, 30}) {
      MpcParams p = params_with(form.kind, horizon);
      p.structure = form.structure;
      ConvexMpc mpc(p);
      std::mt19937 rng(3);
      std::vector<MpcInput> inputs;
      for (int i = 0; i < 20; ++i) inputs.push_back(random_input(p, rng));
      // every other update on a felt ramp: the leaning pyramid (three nonzeros a row)
      for (int i = 1; i < 20; i += 2) inputs[i].ground_normal_world = Vec3(-0.2, 0.1, 1.0).normalized();
      long allocations = 0, mallocs = 0;
      int ok = 0;
      {
        test::AllocationCounter counter;
        for (const MpcInput& in : inputs) ok += mpc.update(in).info.status == MpcStatus::kOk;
        allocations = counter.count();
        mallocs = counter.malloc_count();
      }
      const std::string what = std::string(qp_solver_name(form.kind)) + " " + qp_structure_name(form.structure) +
                               " horizon " + std::to_string(horizon);
      EXPECT_EQ(allocations, 0) << what;
      EXPECT_EQ(mallocs, 0) << what;
      EXPECT_GE(ok, 18) << what;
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

// The same optimum from both forms, update after update (each warm-started from its own previous
// working set), at every horizon the MPC accepts.
void expect_same_optimum(MpcParams p, int updates, unsigned seed, double tolerance, int* active_total, int* compared) {
  p.structure = QpStructure::kCondensed;
  ConvexMpc condensed(p);
  p.structure = QpStructure::kStagewise;
  ConvexMpc stagewise(p);
  std::mt19937 rng(seed);
  for (int i = 0; i < updates; ++i) {
    const MpcInput in = random_input(p, rng);
    const MpcOutput& a = condensed.update(in);
    const MpcOutput& b = stagewise.update(in);
    ASSERT_EQ(a.info.qp_status, b.info.qp_status) << "k " << p.horizon << " update " << i;
    EXPECT_FALSE(a.info.stagewise);
    EXPECT_EQ(b.info.stagewise, a.info.variables > 0);
    if (a.info.status != MpcStatus::kOk) continue;
    const int n = a.info.variables;
    const Eigen::VectorXd& Ua = condensed.last_solution();
    const Eigen::VectorXd& Ub = stagewise.last_solution();
    const double scale = std::max(1.0, Ua.head(n).lpNorm<Eigen::Infinity>());
    EXPECT_LT((Ua.head(n) - Ub.head(n)).lpNorm<Eigen::Infinity>(), tolerance * scale)
        << "k " << p.horizon << " update " << i;
    EXPECT_NEAR(a.info.objective, b.info.objective, tolerance * std::max(1.0, std::abs(a.info.objective)));
    *active_total += a.info.active_constraints;
    ++*compared;
  }
}

TEST(ConvexMpcSolvers, StagewiseGivesTheCondensedOptimumAtEveryHorizon) {
  int active_total = 0, compared = 0;
  for (int horizon = 1; horizon <= kMaxHorizon; ++horizon)
    expect_same_optimum(params_with(QpSolverKind::kLeastDistance, horizon), 9, 500 + horizon, 1e-8, &active_total,
                        &compared);
  EXPECT_GE(compared, 250);        // of 288: only all-swing updates are skipped
  EXPECT_GT(active_total, compared);  // force limits are active: the working sets are not empty
}

// Ill-conditioned MPC problems: force weight 1e-8 and 1e-10 (cond(H) about 1e10 and 1e12), state
// weights over five decades. Both forms give the same status (some of these stop at the
// iteration limit, in both forms alike) and, when optimal, the same forces to 1e-6 of the
// largest (measured: at most 2e-7) and the same objective.
TEST(ConvexMpcSolvers, StagewiseGivesTheCondensedOptimumIllConditioned) {
  int active_total = 0, compared = 0;
  for (double alpha : {1e-8, 1e-10}) {
    for (int horizon : {4, 12, 24, 32}) {
      MpcParams p = params_with(QpSolverKind::kLeastDistance, horizon);
      p.alpha = alpha;
      p.weights << 1e3, 1e3, 1e-1, 1e-2, 1e-2, 1e3, 1e-2, 1e-2, 1e-1, 1e1, 1e1, 1e-1, 0;
      expect_same_optimum(p, 12, 900 + horizon, 1e-6, &active_total, &compared);
    }
  }
  EXPECT_GE(compared, 80);  // of 96
}

}  // namespace
}  // namespace cmpc
