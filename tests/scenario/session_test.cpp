// The simulation session: reset(seed) repeats a fresh session bit for bit, the fall test (armed
// after the stand-up, the trunk-contact condition, the stop after a fall), the operator push, the
// scheduled commands, and a tick that allocates nothing.
#include "cmpc/scenario/session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "cmpc/config/scenario_file.hpp"
#include "support/allocation_counter.hpp"

namespace cmpc::scenario {
namespace {

const std::string kSource = CMPC_SOURCE_DIR;

Scenario scenario(const std::string& name, const std::vector<std::string>& sets = {}) {
  return load_scenario(kSource + "/scenarios/" + name + ".yaml", sets);
}

/// The bytes of what every tick saw and did (true state, estimate, torques, sensors).
std::vector<double> trace(Session& s, int ticks) {
  std::vector<double> out;
  for (int i = 0; i < ticks; ++i) {
    EXPECT_EQ(s.step_scheduled(), StepStatus::kOk) << "tick " << i;
    const TickSample& k = s.last_tick();
    for (const Vec3* v : {&k.truth.p_world_m, &k.truth.v_world_mps, &k.telemetry.estimate.p_world_m,
                          &k.telemetry.estimate.v_world_mps, &k.sensors.gyro_body_radps, &k.sensors.accel_body_mps2})
      out.insert(out.end(), v->data(), v->data() + 3);
    out.insert(out.end(), k.tau_Nm.data(), k.tau_Nm.data() + 12);
    out.push_back(static_cast<double>(k.telemetry.mpc_status));
  }
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A trot on the real sensor path (Kalman estimator, noisy sensors): after reset(7), the run is
// the one of a fresh session seeded 7, bit for bit; another seed gives another run.
TEST(Session, ResetRepeatsAFreshSessionBitForBit) {
  const int ticks = 3000;  // the stand-up, then the trot's first MPC updates
  Scenario sc = scenario("trot_forward", {"estimator=kalman"});
  Session used(sc);
  const std::vector<double> seed1 = trace(used, ticks);
  used.reset(7);
  EXPECT_EQ(used.time_s(), 0.0);
  EXPECT_EQ(used.seed(), 7u);
  EXPECT_FALSE(used.fall().fell);
  const std::vector<double> after_reset = trace(used, ticks);
  sc.seed = 7;
  Session fresh(sc);
  const std::vector<double> fresh7 = trace(fresh, ticks);
  EXPECT_TRUE(same_bits(after_reset, fresh7));
  EXPECT_FALSE(same_bits(seed1, fresh7));  // the seed reaches the sensor noise
  used.reset(7);
  EXPECT_TRUE(same_bits(trace(used, ticks), fresh7));  // and again
}

TEST(Session, FallTestIsArmedAfterTheStandUpAndStopsTheRunWhenAsked) {
  SessionOptions o;
  o.stop_after_fall_s = 0.2;
  Session s(scenario("stand_up", {"robot_overrides.joint_torque_limit_Nm=15"}), o);
  // lying on the ground: far below 0.4 x the nominal height, but the test is not armed yet
  EXPECT_FALSE(s.fall_test_armed());
  ASSERT_EQ(s.step_scheduled(500), StepStatus::kOk);
  EXPECT_LT(s.last_tick().height_above_terrain_m, kFallHeightFraction * s.robot().nominal_body_height_m);
  EXPECT_FALSE(s.fall_test_armed());
  EXPECT_FALSE(s.fall().fell);
  StepStatus status = StepStatus::kOk;
  for (int i = 0; i < 4000 && status == StepStatus::kOk; ++i) status = s.step_scheduled();
  ASSERT_EQ(status, StepStatus::kRunOver);
  EXPECT_TRUE(s.fall_test_armed());
  ASSERT_TRUE(s.fall().fell);
  EXPECT_EQ(s.fall().reason, "trunk too low");
  EXPECT_NEAR(s.fall().time_s, 1.5, 0.01);
  EXPECT_NEAR(s.last_tick().t_s, s.fall().time_s + 0.2, 0.0015);  // the first tick at or after (time sums round)
  EXPECT_EQ(s.time_s(), s.last_tick().t_s);  // that tick was not advanced
  EXPECT_EQ(s.step_scheduled(10), StepStatus::kRunOver);
  EXPECT_EQ(s.time_s(), s.last_tick().t_s);
}

TEST(Session, FallReasonsIncludeTheTrunkContact) {
  BodyState b;
  const double nominal = 0.45;
  EXPECT_EQ(fall_reason(b, 0.40, false, nominal), "");
  EXPECT_EQ(fall_reason(b, 0.40, true, nominal), "trunk touched the terrain");
  EXPECT_EQ(fall_reason(b, kFallHeightFraction * nominal - 1e-6, false, nominal), "trunk too low");
  b.rpy_rad.y() = (kFallAngle_deg + 0.1) * M_PI / 180.0;
  EXPECT_EQ(fall_reason(b, 0.40, false, nominal), "pitch over 60 deg");
}

TEST(Session, AnOperatorPushMovesTheTrunkAndTheScheduleIsTheScenarios) {
  const Scenario sc = scenario("stand", {"initial=standing"});
  Session still(sc), pushed(sc);
  EXPECT_EQ(still.scheduled_command().gait, GaitId::kStand);
  ASSERT_EQ(still.step_scheduled(500), StepStatus::kOk);
  ASSERT_EQ(pushed.step_scheduled(500), StepStatus::kOk);
  pushed.push(Vec3(0.0, 400.0, 0.0), 0.1);
  ASSERT_EQ(still.step_scheduled(200), StepStatus::kOk);
  ASSERT_EQ(pushed.step_scheduled(200), StepStatus::kOk);
  EXPECT_LT(std::abs(still.true_state().p_world_m.y()), 0.005);
  EXPECT_GT(pushed.true_state().p_world_m.y(), 0.02);
  EXPECT_NEAR(pushed.time_s(), 0.7, 1e-9);
  // true_state() is now; the last tick's sample is one tick earlier
  EXPECT_NEAR(pushed.last_tick().t_s, 0.699, 1e-9);
}

// The whole tick (sensors, controller, motor model, pushes, fall test, physics step) allocates
// nothing, on the real sensor path through stand-up, stand and trot.
TEST(Session, StepDoesNotAllocate) {
  Session s(scenario("trot_forward", {"estimator=kalman"}));
  ASSERT_EQ(s.step_scheduled(2000), StepStatus::kOk);  // warm-up: the stand-up
  test::AllocationCounter counter;
  const StepStatus status = s.step_scheduled(3000);
  const long news = counter.count(), mallocs = counter.malloc_count();
  ASSERT_EQ(status, StepStatus::kOk);
  EXPECT_EQ(news, 0);
  EXPECT_EQ(mallocs, 0) << (test::AllocationCounter::counts_malloc() ? "" : "(not counted under ASan)");
  EXPECT_GT(s.true_state().p_world_m.x(), 0.5);  // it really trotted
}

}  // namespace
}  // namespace cmpc::scenario
