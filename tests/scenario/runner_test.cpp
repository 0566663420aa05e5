// The scenario runner end to end on short runs: fall detection, pushes, payload, ground-truth
// estimator, expectation checks.
#include "cmpc/scenario/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cmpc/config/scenario_file.hpp"

namespace cmpc::scenario {
namespace {

const std::string kStandUp = std::string(CMPC_SOURCE_DIR) + "/scenarios/stand_up.yaml";

RunResult run(const std::vector<std::string>& sets, const std::string& tag) {
  const Scenario s = load_scenario(kStandUp, sets);
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / ("cmpc_runner_" + tag)).string();
  return run_scenario(s, o);
}

TEST(Runner, FallReasons) {
  BodyState b;
  b.rpy_rad = Vec3(0.1, -0.2, 3.0);
  const double nominal = 0.45;
  EXPECT_EQ(fall_reason(b, 0.40, false, nominal), "");
  EXPECT_EQ(fall_reason(b, 0.17, false, nominal), "trunk too low");  // below 0.4 x nominal
  EXPECT_EQ(fall_reason(b, 0.19, false, nominal), "");
  EXPECT_EQ(fall_reason(b, 0.40, true, nominal), "trunk touched the terrain");
  b.rpy_rad.x() = -61.0 * M_PI / 180.0;
  EXPECT_EQ(fall_reason(b, 0.40, false, nominal), "roll over 60 deg");
  b.rpy_rad.x() = 0.0;
  b.rpy_rad.y() = 61.0 * M_PI / 180.0;
  EXPECT_EQ(fall_reason(b, 0.40, false, nominal), "pitch over 60 deg");
  b.rpy_rad.y() = 59.0 * M_PI / 180.0;
  EXPECT_EQ(fall_reason(b, 0.40, false, nominal), "");
}

TEST(Runner, StandsUpAndPasses) {
  const RunResult r = run({"duration_s=2.5", "expect.windows[0].to_s=2.5"}, "stand");
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(r.summary["final_position_m"][2].get<double>(), 0.45, 0.01);
  EXPECT_GT(r.realtime_factor, 1.0);
  EXPECT_TRUE(std::filesystem::exists(r.out_dir + "/log.csv"));
}

TEST(Runner, WeakMotorsFallAndTheRunStopsEarly) {
  const RunResult r = run({"duration_s=4", "robot_overrides.torque_limit_Nm=15", "expect.windows=[]"}, "weak");
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.completed);
  EXPECT_FALSE(r.passed);  // no_fall: true
  EXPECT_LT(r.sim_time_s, 2.5);
  EXPECT_EQ(r.summary["fall_reason"], "trunk too low");
  EXPECT_NEAR(r.summary["fall_time_s"].get<double>(), 1.5, 0.01);  // armed when the stand-up ends
}

TEST(Runner, APushShowsInThePeakVelocity) {
  const std::vector<std::string> base = {"duration_s=2.5", "initial=standing", "expect={}"};
  const RunResult still = run(base, "still");
  std::vector<std::string> pushed = base;
  pushed.push_back("disturbances=[{t_s: 1.0, type: push, force_N: [0, 400, 0], duration_s: 0.1}]");
  const RunResult p = run(pushed, "push");
  EXPECT_LT(still.summary["peak"]["vy_mps"].get<double>(), 0.02);
  EXPECT_GT(p.summary["peak"]["vy_mps"].get<double>(), 0.15);
  // the same push in the body frame (yaw about 0, roll small): nearly the same effect
  std::vector<std::string> body = base;
  body.push_back("disturbances=[{t_s: 1.0, type: push, force_N: [0, 400, 0], duration_s: 0.1, frame: body}]");
  EXPECT_NEAR(run(body, "push_body").summary["peak"]["vy_mps"].get<double>(),
              p.summary["peak"]["vy_mps"].get<double>(), 0.1 * p.summary["peak"]["vy_mps"].get<double>());
}

TEST(Runner, PayloadLowersTheStance) {
  const RunResult light = run({"duration_s=2.5", "expect={}"}, "light");
  const RunResult heavy = run({"duration_s=2.5", "expect={}", "robot_overrides.payload_kg=15"}, "heavy");
  EXPECT_FALSE(heavy.fell);
  EXPECT_LT(heavy.summary["final_position_m"][2].get<double>(), light.summary["final_position_m"][2].get<double>() - 0.003);
}

TEST(Runner, GroundTruthEstimatorHasNoError) {
  const RunResult r = run({"duration_s=2.5", "estimator=ground_truth", "expect={}"}, "gt");
  EXPECT_DOUBLE_EQ(r.summary["estimator"]["velocity_rms_error_mps"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(r.summary["estimator"]["height_rms_error_m"].get<double>(), 0.0);
}

TEST(Runner, ChecksReportValuesAndFailures) {
  const RunResult r = run({"duration_s=2.5", "expect.windows[0].to_s=2.5", "expect.max_x_m=-1",
                           "expect.final_yaw_deg=[-1, 1]"}, "checks");
  EXPECT_FALSE(r.passed);
  bool saw_max_x = false;
  for (const CheckResult& c : r.checks) {
    if (c.name == "max_x_m") {
      saw_max_x = true;
      EXPECT_FALSE(c.passed);
    } else {
      EXPECT_TRUE(c.passed) << c.name;
    }
  }
  EXPECT_TRUE(saw_max_x);
  EXPECT_EQ(r.summary["expect"]["passed"], false);
}

}  // namespace
}  // namespace cmpc::scenario
