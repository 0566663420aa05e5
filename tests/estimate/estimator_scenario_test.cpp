// The estimator in closed loop (`estimator: kalman`) on the 1 m/s trot of the suite: the issue's
// error targets, and sensor noise and bias within the robot file's bounds (other seeds, no noise,
// the configured noise) not breaking the run.
#include <gtest/gtest.h>

#include <algorithm>

#include "cmpc/scenario/runner.hpp"
#include "cmpc/scenario/session.hpp"
#include "cmpc/config/scenario_file.hpp"

namespace cmpc::scenario {
namespace {

RunMetrics run_trot(const std::vector<std::string>& sets, std::uint64_t seed) {
  const Scenario s = load_scenario(std::string(CMPC_SOURCE_DIR) + "/scenarios/trot_forward.yaml", sets);
  RunOptions o;
  o.seed = seed;
  o.record_log = false;
  return run_scenario(s, o).metrics;
}

void expect_targets(const RunMetrics& r) {
  EXPECT_TRUE(r.passed);
  const EstimatorMetrics& e = r.estimator;
  EXPECT_EQ(e.kind, EstimatorChoice::kKalman);
  EXPECT_LT(e.velocity_rms_error_mps.value(), 0.05);
  EXPECT_LT(e.height_rms_error_m.value(), 0.02);
  EXPECT_LT(e.orientation_rms_error_deg.value(), 0.5);
  EXPECT_GT(e.distance_travelled_m.value(), 5.0);
  EXPECT_LT(e.position_drift_per_m.value(), 0.02);
}

TEST(EstimatorScenario, TrotMeetsTheTargetsWithConfiguredNoise) {
  for (std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    expect_targets(run_trot({"estimator=kalman"}, seed));
  }
}

TEST(EstimatorScenario, TrotMeetsTheTargetsWithoutNoise) {
  expect_targets(run_trot({"estimator=kalman", "robot_overrides.sensor_noise_scale=0"}, 1));
}

// Up and down the 15 deg ramps of slope_trot: the ground prior must follow a ramp whose steps
// rise less than its gate (a level-only prior kept the estimate flat: 0.42 m RMS).
TEST(EstimatorScenario, SlopeHeightFollowsTheRamp) {
  const Scenario s = load_scenario(std::string(CMPC_SOURCE_DIR) + "/scenarios/slope_trot.yaml", {"estimator=kalman"});
  RunOptions o;
  o.seed = 1;
  const RunMetrics r = run_scenario(s, o).metrics;
  EXPECT_TRUE(r.passed);
  EXPECT_LT(r.estimator.height_rms_error_m.value(), 0.05);
  EXPECT_LT(r.estimator.velocity_rms_error_mps.value(), 0.05);
}

// The felt friction (estimate/friction_estimate.hpp) in closed loop: the Mini Cheetah pushed
// sideways on friction 0.4. Its feet slide, the MPC's mu comes down and the trot holds; with mu
// fixed at 0.6 the same run falls (the scenario's comment: 20/20 and 10/20 noise seeds).
TEST(EstimatorScenario, FeltFrictionHoldsAPushOnALowFrictionFloor) {
  const std::string path = std::string(CMPC_SOURCE_DIR) + "/scenarios/mini_cheetah/trot_push_low_friction.yaml";
  auto run = [&](const std::vector<std::string>& sets, double* min_mu, long* slips) {
    RunOptions o;
    o.record_log = false;
    o.on_tick = [&](Session& session) {
      const ControllerTelemetry& t = session.last_tick().telemetry;
      *min_mu = std::min(*min_mu, t.friction_mu);
      *slips = t.friction_slips;
    };
    return run_scenario(load_scenario(path, sets), o).metrics;
  };
  double min_mu = 1.0;
  long slips = 0;
  const RunMetrics felt = run({}, &min_mu, &slips);
  EXPECT_TRUE(felt.passed);
  EXPECT_GT(slips, 0);
  EXPECT_LT(min_mu, 0.5);
  double fixed_mu = 1.0;
  long fixed_slips = 0;
  const RunMetrics fixed = run({"controller_overrides.friction.enabled=false"}, &fixed_mu, &fixed_slips);
  EXPECT_DOUBLE_EQ(fixed_mu, 0.6);
  EXPECT_EQ(fixed_slips, 0);
  EXPECT_TRUE(fixed.fell);
}

TEST(EstimatorScenario, FeltFrictionSlowsATopSpeedRunOnASlipperyFloor) {
  // pace and three_leg commanded to their top speed on friction 0.4: the envelope's speed limits
  // shrink with the felt friction and they slow down; with the limits fixed they fail (seed 1:
  // three_leg falls, pace rolls past the scenario's 30 deg)
  for (const char* name : {"pace_top_speed_low_friction", "three_leg_top_speed_low_friction"}) {
    const std::string path = std::string(CMPC_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    RunOptions o;
    o.record_log = false;
    const RunMetrics scaled = run_scenario(load_scenario(path), o).metrics;
    EXPECT_TRUE(scaled.passed) << name;
    const RunMetrics fixed =
        run_scenario(load_scenario(path, {"controller_overrides.transitions.envelope_follows_friction=false"}), o).metrics;
    EXPECT_FALSE(fixed.passed) << name;
  }
}

}  // namespace
}  // namespace cmpc::scenario
