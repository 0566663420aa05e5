// MPC faults: a QP that fails (infeasible, iteration limit) and an update that overruns its time
// budget. Each is forced; the controller counts it, follows the previous plan shifted in time,
// and the safety guard falls back to damping only when the faults persist.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/control/locomotion_controller.hpp"
#include "cmpc/control/safety.hpp"
#include "cmpc/qp/qp_types.hpp"
#include "cmpc/sim/simulation.hpp"

namespace cmpc {
namespace {

const std::string kSource = CMPC_SOURCE_DIR;

struct Loop {
  RobotModel robot = load_robot_model(kSource + "/robots/cheetah3.yaml");
  sim::Simulation simulation{robot, [] {
                               sim::SimulationOptions o;
                               o.initial_lying = false;
                               return o;
                             }()};
  SensorReadings sensors;
  BodyState truth;
  JointTorques torques;
  ControllerTelemetry telemetry;
  OperatorCommand command;

  void tick(Controller& c, int i) {
    command.gait = i < 300 ? GaitId::kStand : GaitId::kTrot;
    simulation.read_sensors(sensors);
    simulation.true_state(truth);
    c.tick(sensors, &truth, command, torques, telemetry);
    ASSERT_TRUE(torques.tau_Nm.allFinite());
    ASSERT_LE(torques.tau_Nm.cwiseAbs().maxCoeff(), robot.joint_torque_limit_Nm.maxCoeff() + 1e-9);
    simulation.set_torques(torques.tau_Nm);
    ASSERT_EQ(simulation.tick(), sim::TickStatus::kOk);
  }
  /// Stands, trots for 1 s in all, then ticks until an MPC update has run; returns the next tick.
  int trot_to_fresh_plan(Controller& c) {
    int i = 0;
    for (; i < 1000; ++i) tick(c, i);  // stand, then trot
    while (!telemetry.mpc_solved_this_tick) tick(c, i++);
    return i;
  }
  bool standing() {
    simulation.true_state(truth);
    return truth.p_world_m.z() > 0.35 && std::abs(truth.rpy_rad.x()) < 0.3 && std::abs(truth.rpy_rad.y()) < 0.3;
  }
};

std::unique_ptr<Controller> guarded(const Loop& loop, std::map<std::string, std::string> overrides) {
  ControllerSetup setup;
  setup.robot = &loop.robot;
  setup.config_dir = kSource + "/config";
  setup.overrides = std::move(overrides);
  setup.estimator = EstimatorChoice::kGroundTruth;
  setup.starts_lying = false;
  return make_controller(setup);
}

TEST(MpcFaults, OverrunsFollowThePreviousPlanShiftedInTime) {
  Loop loop;
  const ControllerConfig config = load_controller_config(kSource + "/config");
  LocomotionController c(loop.robot, config, nullptr, sim::kTickPeriod_s);
  // Outside the overrun phase the budget is one no update reaches (1e12 us), not the default (the
  // update period): on a loaded machine a descheduled update can take longer than 20 ms of wall
  // time, and it would be counted as an overrun.
  constexpr double kNeverReached_us = 1e12;
  c.mpc_supervisor().set_time_budget_us(kNeverReached_us);
  const GaitParams& trot = config.gaits[static_cast<int>(GaitId::kTrot)];
  const double dt = trot.mpc_dt_s();
  int i = loop.trot_to_fresh_plan(c);  // a good update: keep its plan
  ASSERT_FALSE(loop.telemetry.mpc_fault);
  ASSERT_NE(c.mpc_supervisor().last_good(), nullptr);
  const auto plan = c.mpc_supervisor().last_good()->forces_world_N;
  const int good_tick = i - 1;
  // every update overruns a 1 ns budget: three updates are counted and follow the kept plan
  c.mpc_supervisor().set_time_budget_us(1e-3);
  int faulted = 0;
  while (faulted < 3) {
    loop.tick(c, i++);
    if (!loop.telemetry.mpc_solved_this_tick) continue;
    ++faulted;
    EXPECT_TRUE(loop.telemetry.mpc_fault);
    EXPECT_EQ(loop.telemetry.mpc_overruns, faulted);
    EXPECT_EQ(loop.telemetry.mpc_consecutive_faults, faulted);
    const int step = std::min(trot.horizon_steps - 1, static_cast<int>((i - 1 - good_tick) * 0.001 / dt + 1e-9));
    // the plan's step the elapsed time has reached (+-1: the tick sum rounds at step boundaries)
    bool matched = false;
    for (int s = std::max(0, step - 1); s <= std::min(trot.horizon_steps - 1, step + 1); ++s) {
      bool all = true;
      for (int leg = 0; leg < kNumLegs; ++leg)
        if (c.leg(leg).contact) all = all && loop.telemetry.f_world_N[leg].isApprox(plan[s][leg], 1e-12);
      matched = matched || all;
    }
    EXPECT_TRUE(matched) << "update " << faulted << ": forces are not the kept plan's step " << step;
  }
  // back within budget: the count stays, the streak resets
  c.mpc_supervisor().set_time_budget_us(kNeverReached_us);
  for (int k = 0; k < 200; ++k) loop.tick(c, i++);
  EXPECT_EQ(loop.telemetry.mpc_overruns, 3);
  EXPECT_EQ(loop.telemetry.mpc_consecutive_faults, 0);
  EXPECT_TRUE(loop.standing());
}

TEST(MpcFaults, PersistentOverrunsFallBackToDamping) {
  Loop loop;
  auto c = guarded(loop, {{"safety.mpc_time_budget_us", "0.001"}});
  for (int i = 0; i < 600; ++i) loop.tick(*c, i);
  EXPECT_TRUE(loop.telemetry.safe_mode);
  EXPECT_EQ(loop.telemetry.safety.safe_mode_reason, static_cast<int>(SafeModeReason::kMpcFault));
  EXPECT_GE(loop.telemetry.mpc_overruns, SafetyParams{}.mpc_fault_persist_updates);
}

TEST(MpcFaults, QpIterationLimitIsCountedAndPersistentFailureDamps) {
  Loop loop;
  // one iteration for a QP whose force bounds make many rows active at once
  auto c = guarded(loop, {{"mpc.qp_max_iterations", "1"}, {"mpc.f_min_N", "300"}});
  int first_failure_tick = -1;
  for (int i = 0; i < 600; ++i) {
    loop.tick(*c, i);
    if (first_failure_tick < 0 && loop.telemetry.mpc_qp_failures > 0) first_failure_tick = i;
  }
  EXPECT_GE(first_failure_tick, 0);
  EXPECT_EQ(loop.telemetry.mpc_status, MpcStatus::kQpFailed);
  EXPECT_TRUE(loop.telemetry.safe_mode);
  EXPECT_EQ(loop.telemetry.safety.safe_mode_reason, static_cast<int>(SafeModeReason::kMpcFault));
  EXPECT_GE(loop.telemetry.mpc_qp_failures, SafetyParams{}.mpc_fault_persist_updates);
}

// The forces of the stance feet are the kept plan's at the step the elapsed time has reached
// (+-1: the tick sum rounds at step boundaries); returns that step, or -1 when none matches.
int matched_plan_step(const LocomotionController& c, const ControllerTelemetry& t,
                      const std::array<std::array<Vec3, kNumLegs>, kMaxHorizon>& plan, int steps, double elapsed_s,
                      double dt) {
  const int step = std::min(steps - 1, static_cast<int>(elapsed_s / dt + 1e-9));
  for (int s = std::max(0, step - 1); s <= std::min(steps - 1, step + 1); ++s) {
    bool all = true;
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (c.leg(leg).contact) all = all && t.f_world_N[leg].isApprox(plan[s][leg], 1e-12);
    if (all) return s;
  }
  return -1;
}

TEST(MpcFaults, InfeasibleQpFollowsThePreviousPlanShiftedInTime) {
  Loop loop;
  const ControllerConfig config = load_controller_config(kSource + "/config");
  LocomotionController c(loop.robot, config, nullptr, sim::kTickPeriod_s);
  const GaitParams& trot = config.gaits[static_cast<int>(GaitId::kTrot)];
  const double dt = trot.mpc_dt_s();
  int i = loop.trot_to_fresh_plan(c);
  ASSERT_FALSE(loop.telemetry.mpc_fault);
  ASSERT_EQ(loop.telemetry.mpc_qp_failures, 0);
  const auto plan = c.mpc_supervisor().last_good()->forces_world_N;
  const int good_tick = i - 1;
  // the next four updates' QPs are infeasible: the solver says so, each is counted, and the
  // forces follow the kept plan's later steps
  c.mpc_supervisor().inject_infeasible_qps(c.mpc_supervisor().updates(), 4);
  int faulted = 0, latest_step = 0;
  while (faulted < 4) {
    loop.tick(c, i++);
    if (!loop.telemetry.mpc_solved_this_tick) continue;
    ++faulted;
    EXPECT_TRUE(loop.telemetry.mpc_fault);
    EXPECT_EQ(loop.telemetry.mpc_status, MpcStatus::kQpFailed);
    EXPECT_EQ(loop.telemetry.mpc_qp_status, QpStatus::kInfeasible);
    EXPECT_EQ(loop.telemetry.mpc_qp_failures, faulted);
    EXPECT_EQ(loop.telemetry.mpc_consecutive_faults, faulted);
    const int s = matched_plan_step(c, loop.telemetry, plan, trot.horizon_steps, (i - 1 - good_tick) * 0.001, dt);
    EXPECT_GE(s, 0) << "update " << faulted << ": forces are not the kept plan's";
    latest_step = std::max(latest_step, s);
  }
  EXPECT_GE(latest_step, 2) << "the faults should reach the plan's later steps";
  // the next update is feasible again: the count stays, the streak resets, the trot goes on
  for (int k = 0; k < 500; ++k) loop.tick(c, i++);
  EXPECT_EQ(loop.telemetry.mpc_qp_failures, 4);
  EXPECT_EQ(loop.telemetry.mpc_consecutive_faults, 0);
  EXPECT_EQ(loop.telemetry.mpc_qp_status, QpStatus::kOptimal);
  EXPECT_TRUE(loop.standing());
}

TEST(MpcFaults, BriefInfeasibleQpDoesNotDampButAPersistentOneDoes) {
  const int persist = SafetyParams{}.mpc_fault_persist_updates;
  {  // one update short of the guard's limit, during the trot: counted, no damping
    Loop loop;
    auto c = guarded(loop, {{"faults.infeasible_qp_first_update", "60"},
                            {"faults.infeasible_qp_updates", std::to_string(persist - 1)}});
    int max_streak = 0;
    bool saw_infeasible = false;
    for (int i = 0; i < 2500; ++i) {
      loop.tick(*c, i);
      max_streak = std::max(max_streak, loop.telemetry.mpc_consecutive_faults);
      saw_infeasible = saw_infeasible || loop.telemetry.mpc_qp_status == QpStatus::kInfeasible;
    }
    EXPECT_TRUE(saw_infeasible);
    EXPECT_EQ(max_streak, persist - 1);
    EXPECT_EQ(loop.telemetry.mpc_qp_failures, persist - 1);
    EXPECT_FALSE(loop.telemetry.safe_mode);
    EXPECT_TRUE(loop.standing());
  }
  {  // persistent: the guard damps once `persist` updates in a row have failed
    Loop loop;
    auto c = guarded(loop, {{"faults.infeasible_qp_first_update", "60"}, {"faults.infeasible_qp_updates", "1000000"}});
    int streak_at_damping = -1;
    for (int i = 0; i < 2500; ++i) {
      loop.tick(*c, i);
      if (streak_at_damping < 0 && loop.telemetry.safe_mode) streak_at_damping = loop.telemetry.mpc_consecutive_faults;
    }
    EXPECT_TRUE(loop.telemetry.safe_mode);
    EXPECT_EQ(loop.telemetry.safety.safe_mode_reason, static_cast<int>(SafeModeReason::kMpcFault));
    EXPECT_EQ(streak_at_damping, persist);
    EXPECT_EQ(loop.telemetry.mpc_qp_failures, persist);
  }
}

TEST(MpcFaults, TheControllerRunsAtAValidTickPeriodOnly) {
  Loop loop;
  const ControllerConfig config = load_controller_config(kSource + "/config");
  for (double bad : {0.0, -0.001, std::nan(""), config.locomotion.mpc_update_period_s * 2})
    EXPECT_THROW(LocomotionController(loop.robot, config, nullptr, bad), std::invalid_argument) << bad;
  ControllerSetup setup;
  setup.robot = &loop.robot;
  setup.config_dir = kSource + "/config";
  setup.tick_period_s = 0.0;
  EXPECT_THROW(make_controller(setup), std::invalid_argument);
}

TEST(MpcFaults, SafetyOverridesAreValidated) {
  Loop loop;
  EXPECT_THROW(guarded(loop, {{"safety.bogus", "1"}}), ControllerConfigError);
  EXPECT_THROW(guarded(loop, {{"safety.fault_persist_ticks", "2.5"}}), ControllerConfigError);
  EXPECT_THROW(guarded(loop, {{"safety.enabled", "maybe"}}), ControllerConfigError);
  EXPECT_THROW(guarded(loop, {{"faults.bogus", "1"}}), ControllerConfigError);
  EXPECT_THROW(guarded(loop, {{"faults.infeasible_qp_updates", "-1"}}), ControllerConfigError);
  EXPECT_NE(dynamic_cast<SafetyGuard*>(guarded(loop, {}).get()), nullptr);
  EXPECT_EQ(dynamic_cast<SafetyGuard*>(guarded(loop, {{"safety.enabled", "false"}}).get()), nullptr);
}

}  // namespace
}  // namespace cmpc
