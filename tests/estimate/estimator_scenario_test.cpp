// The estimator in closed loop (`estimator: kalman`) on the 1 m/s trot of the suite: the issue's
// error targets, and sensor noise and bias within the robot file's bounds (other seeds, no noise,
// the configured noise) not breaking the run.
#include <gtest/gtest.h>

#include <filesystem>

#include "cmpc/scenario/runner.hpp"
#include "cmpc/config/scenario_file.hpp"

namespace cmpc::scenario {
namespace {

RunResult run_trot(const std::vector<std::string>& sets, std::uint64_t seed, const std::string& tag) {
  const Scenario s = load_scenario(std::string(CMPC_SOURCE_DIR) + "/scenarios/trot_forward.yaml", sets);
  RunOptions o;
  o.seed = seed;
  o.out_dir = (std::filesystem::temp_directory_path() / ("cmpc_estimator_" + tag)).string();
  return run_scenario(s, o);
}

void expect_targets(const RunResult& r) {
  EXPECT_TRUE(r.passed);
  const auto& e = r.summary["estimator"];
  EXPECT_EQ(e["kind"], "kalman");
  EXPECT_LT(e["velocity_rms_error_mps"].get<double>(), 0.05);
  EXPECT_LT(e["height_rms_error_m"].get<double>(), 0.02);
  EXPECT_LT(e["orientation_rms_error_deg"].get<double>(), 0.5);
  EXPECT_GT(e["distance_travelled_m"].get<double>(), 5.0);
  EXPECT_LT(e["position_drift_per_m"].get<double>(), 0.02);
}

TEST(EstimatorScenario, TrotMeetsTheTargetsWithConfiguredNoise) {
  for (std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    expect_targets(run_trot({"estimator=kalman"}, seed, "trot" + std::to_string(seed)));
  }
}

TEST(EstimatorScenario, TrotMeetsTheTargetsWithoutNoise) {
  expect_targets(run_trot({"estimator=kalman", "robot_overrides.sensor_noise_scale=0"}, 1, "trot_clean"));
}

// Up and down the 15 deg ramps of slope_trot: the ground prior must follow a ramp whose steps
// rise less than its gate (a level-only prior kept the estimate flat: 0.42 m RMS).
TEST(EstimatorScenario, SlopeHeightFollowsTheRamp) {
  const Scenario s = load_scenario(std::string(CMPC_SOURCE_DIR) + "/scenarios/slope_trot.yaml", {"estimator=kalman"});
  RunOptions o;
  o.seed = 1;
  o.out_dir = (std::filesystem::temp_directory_path() / "cmpc_estimator_slope").string();
  const RunResult r = run_scenario(s, o);
  EXPECT_TRUE(r.passed);
  const auto& e = r.summary["estimator"];
  EXPECT_LT(e["height_rms_error_m"].get<double>(), 0.05);
  EXPECT_LT(e["velocity_rms_error_mps"].get<double>(), 0.05);
}

}  // namespace
}  // namespace cmpc::scenario
