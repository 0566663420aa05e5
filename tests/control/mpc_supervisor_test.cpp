// The MPC's supervision (src/cmpc/control/mpc_supervisor.hpp) on made-up update outputs: a good
// plan is kept, a failed or overrun update follows it shifted in time, faults are counted.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cmpc/control/mpc_supervisor.hpp"

namespace cmpc {
namespace {

constexpr double kPeriod_s = 0.03;
constexpr double kStep_s = 0.0275;
constexpr int kSteps = 12;

// A good output whose step n pushes leg l with (n, l, 100 + n).
MpcOutput good_output() {
  MpcOutput out;
  out.info.status = MpcStatus::kOk;
  out.info.qp_status = QpStatus::kOptimal;
  out.info.total_us = 500.0;
  for (int n = 0; n < kSteps; ++n)
    for (int leg = 0; leg < kNumLegs; ++leg) out.forces_world_N[n][leg] = Vec3(n, leg, 100.0 + n);
  out.f_world_N = out.forces_world_N[0];
  return out;
}

MpcOutput failed_output(QpStatus qp_status) {
  MpcOutput out;
  out.info.status = MpcStatus::kQpFailed;
  out.info.qp_status = qp_status;
  out.info.total_us = 500.0;
  return out;
}

TEST(MpcSupervisor, AGoodUpdateIsKeptAndCommanded) {
  MpcSupervisor s(kPeriod_s);
  const MpcOutput good = good_output();
  std::array<Vec3, kNumLegs> f{};
  s.review(good, kSteps, kStep_s, f);
  EXPECT_FALSE(s.fault());
  EXPECT_EQ(s.last_good(), &good);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(f[leg], good.f_world_N[leg]);
  EXPECT_EQ(s.consecutive_faults(), 0);
  EXPECT_EQ(s.qp_failures(), 0);
}

TEST(MpcSupervisor, AFailedUpdateFollowsTheShiftedPreviousPlan) {
  MpcSupervisor s(kPeriod_s);
  const MpcOutput good = good_output(), failed = failed_output(QpStatus::kInfeasible);
  std::array<Vec3, kNumLegs> f{};
  s.review(good, kSteps, kStep_s, f);
  for (int k = 1; k <= 3; ++k) {
    for (int t = 0; t < 30; ++t) s.advance(0.001);  // 30 ms per update
    s.review(failed, kSteps, kStep_s, f);
    const int step = static_cast<int>(k * 0.030 / kStep_s + 1e-9);
    EXPECT_TRUE(s.fault());
    EXPECT_EQ(s.consecutive_faults(), k);
    EXPECT_EQ(s.qp_failures(), k);
    EXPECT_EQ(s.last_good(), &good);
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(f[leg], good.forces_world_N[step][leg]) << "update " << k;
  }
  // long after the plan: its last step repeats
  for (int t = 0; t < 1000; ++t) s.advance(0.001);
  s.review(failed, kSteps, kStep_s, f);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(f[leg], good.forces_world_N[kSteps - 1][leg]);
  // a good update ends the streak; the count stays
  s.review(good, kSteps, kStep_s, f);
  EXPECT_FALSE(s.fault());
  EXPECT_EQ(s.consecutive_faults(), 0);
  EXPECT_EQ(s.qp_failures(), 4);
}

TEST(MpcSupervisor, WithoutAPlanAFailedUpdateKeepsTheForces) {
  MpcSupervisor s(kPeriod_s);
  std::array<Vec3, kNumLegs> f{};
  f[2] = Vec3(1.0, 2.0, 3.0);
  s.review(failed_output(QpStatus::kIterationLimit), kSteps, kStep_s, f);
  EXPECT_TRUE(s.fault());
  EXPECT_EQ(f[2], Vec3(1.0, 2.0, 3.0));
  // and after forget_plan() (a fresh start of locomotion) too
  s.review(good_output(), kSteps, kStep_s, f);
  s.forget_plan();
  f[2] = Vec3(4.0, 5.0, 6.0);
  s.advance(0.05);
  s.review(failed_output(QpStatus::kInfeasible), kSteps, kStep_s, f);
  EXPECT_EQ(f[2], Vec3(4.0, 5.0, 6.0));
}

TEST(MpcSupervisor, NoStanceFeetIsNotAFault) {
  MpcSupervisor s(kPeriod_s);
  MpcOutput out = good_output();
  out.info.status = MpcStatus::kNoStanceFeet;
  std::array<Vec3, kNumLegs> f{};
  s.review(out, kSteps, kStep_s, f);
  EXPECT_FALSE(s.fault());
  EXPECT_EQ(s.qp_failures(), 0);
}

TEST(MpcSupervisor, BudgetOverrunsAreFaultsOnlyWithAnExplicitBudget) {
  MpcSupervisor s(kPeriod_s);
  MpcOutput slow = good_output();
  slow.info.total_us = kPeriod_s * 1e6 + 1.0;  // slower than the update period
  std::array<Vec3, kNumLegs> f{};
  s.review(slow, kSteps, kStep_s, f);
  EXPECT_EQ(s.overruns(), 1);
  EXPECT_FALSE(s.fault());  // no explicit budget: counted only
  EXPECT_EQ(s.last_good(), &slow);
  const MpcOutput good = good_output();
  s.review(good, kSteps, kStep_s, f);
  s.set_time_budget_us(400.0);  // good_output() takes 500 us
  MpcOutput late = good_output();
  late.f_world_N[0] = Vec3(-1.0, -1.0, -1.0);
  s.review(late, kSteps, kStep_s, f);
  EXPECT_TRUE(s.fault());
  EXPECT_EQ(s.overruns(), 2);
  EXPECT_EQ(s.consecutive_faults(), 1);
  EXPECT_EQ(s.qp_failures(), 0);
  EXPECT_EQ(s.last_good(), &good);
  EXPECT_EQ(f[0], good.forces_world_N[0][0]);  // the kept plan, not the late one
}

TEST(MpcSupervisor, ReportsToTheTelemetry) {
  MpcSupervisor s(kPeriod_s);
  std::array<Vec3, kNumLegs> f{};
  s.review(good_output(), kSteps, kStep_s, f);
  s.review(failed_output(QpStatus::kInfeasible), kSteps, kStep_s, f);
  ControllerTelemetry t;
  s.report(t);
  EXPECT_EQ(t.mpc_status, MpcStatus::kQpFailed);
  EXPECT_EQ(t.mpc_qp_status, QpStatus::kInfeasible);
  EXPECT_TRUE(t.mpc_fault);
  EXPECT_EQ(t.mpc_consecutive_faults, 1);
  EXPECT_EQ(t.mpc_qp_failures, 1);
  EXPECT_EQ(t.mpc_overruns, 0);
}

TEST(MpcSupervisor, RejectsANonPositiveUpdatePeriod) {
  EXPECT_THROW(MpcSupervisor(0.0), std::invalid_argument);
  EXPECT_THROW(MpcSupervisor(-0.03), std::invalid_argument);
  EXPECT_THROW(MpcSupervisor(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace cmpc
