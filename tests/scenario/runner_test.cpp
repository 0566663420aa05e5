// The scenario runner end to end on short runs: fall detection, pushes, payload, ground-truth
// estimator, expectation checks, the output files and their write errors.
#include "cmpc/scenario/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cmpc/scenario/run_outputs.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/scenario/session.hpp"

namespace cmpc::scenario {
namespace {

const std::string kStandUp = std::string(CMPC_SOURCE_DIR) + "/scenarios/stand_up.yaml";

RunMetrics run(const std::vector<std::string>& sets) {
  RunOptions o;
  o.record_log = false;
  return run_scenario(load_scenario(kStandUp, sets), o).metrics;
}

std::string temp_dir(const std::string& tag) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("cmpc_runner_" + tag)).string();
  std::filesystem::remove_all(dir);
  return dir;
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
  const RunMetrics r = run({"duration_s=2.5", "expect.windows[0].to_s=2.5"});
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(r.final_state.p_world_m.z(), 0.45, 0.01);
  // the real-time factor is reported (how fast the machine ran it is a benchmark's business, not a
  // pass/fail test's: under a sanitizer on a loaded machine it is below 1)
  EXPECT_GT(r.wall_time_s, 0.0);
  EXPECT_DOUBLE_EQ(r.realtime_factor, r.sim_time_s / r.wall_time_s);
  EXPECT_NEAR(r.sim_time_s, 2.5, 1e-9);
  ASSERT_EQ(r.windows.size(), 1u);
  EXPECT_GT(r.windows[0].samples, 0);
  EXPECT_FALSE(r.mpc.solve_us.empty());  // the MPC ran after the stand-up
  EXPECT_EQ(r.mpc.solve_us.size(), r.mpc.solve_t_s.size());
  EXPECT_LE(r.mpc.solve_us_median.value(), r.mpc.solve_us_max.value());
  EXPECT_FALSE(r.safety.safe_mode_time_s.has_value());
}

TEST(Runner, WeakMotorsFallAndTheRunStopsEarly) {
  const RunMetrics r = run({"duration_s=4", "robot_overrides.joint_torque_limit_Nm=15", "expect.windows=[]"});
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.completed);
  EXPECT_FALSE(r.passed);  // no_fall: true
  EXPECT_LT(r.sim_time_s, 2.5);
  EXPECT_NEAR(r.sim_time_s, r.fall_time_s + 0.5, 0.0015);  // runs on 0.5 s (to the tick) after the fall
  EXPECT_EQ(r.fall_reason, "trunk too low");
  EXPECT_NEAR(r.fall_time_s, 1.5, 0.01);  // armed when the stand-up ends
}

TEST(Runner, AFallFailsEvenWithoutAnExpectBlock) {
  // no `expect` at all: no_fall is the default expectation
  const RunMetrics r = run({"duration_s=4", "robot_overrides.joint_torque_limit_Nm=15", "expect={}"});
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.passed);
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_EQ(r.checks[0].name, "no_fall");
  EXPECT_FALSE(r.checks[0].passed);
  EXPECT_EQ(r.checks[0].value, 0.0);  // the value means "did not fall": false
  // a scenario may allow the fall explicitly
  const RunMetrics allowed = run({"duration_s=4", "robot_overrides.joint_torque_limit_Nm=15", "expect={no_fall: false}"});
  EXPECT_TRUE(allowed.fell);
  EXPECT_TRUE(allowed.passed);
}

TEST(Runner, APushShowsInThePeakVelocity) {
  const std::vector<std::string> base = {"duration_s=2.5", "initial=standing", "expect={}"};
  const RunMetrics still = run(base);
  std::vector<std::string> pushed = base;
  pushed.push_back("disturbances=[{t_s: 1.0, type: push, force_N: [0, 400, 0], duration_s: 0.1}]");
  const RunMetrics p = run(pushed);
  EXPECT_LT(still.peak_vy_mps, 0.02);
  EXPECT_GT(p.peak_vy_mps, 0.15);
  // the same push in the body frame (yaw about 0, roll small): nearly the same effect
  std::vector<std::string> body = base;
  body.push_back("disturbances=[{t_s: 1.0, type: push, force_N: [0, 400, 0], duration_s: 0.1, frame: body}]");
  EXPECT_NEAR(run(body).peak_vy_mps, p.peak_vy_mps, 0.1 * p.peak_vy_mps);
}

TEST(Runner, PayloadLowersTheStance) {
  const RunMetrics light = run({"duration_s=2.5", "expect={}"});
  const RunMetrics heavy = run({"duration_s=2.5", "expect={}", "robot_overrides.payload_kg=15"});
  EXPECT_FALSE(heavy.fell);
  EXPECT_LT(heavy.final_state.p_world_m.z(), light.final_state.p_world_m.z() - 0.003);
}

TEST(Runner, GroundTruthEstimatorHasNoError) {
  const RunMetrics r = run({"duration_s=2.5", "estimator=ground_truth", "expect={}"});
  EXPECT_DOUBLE_EQ(r.estimator.velocity_rms_error_mps.value(), 0.0);
  EXPECT_DOUBLE_EQ(r.estimator.height_rms_error_m.value(), 0.0);
}

// The airborne fraction counts the window's ticks with no foot on the ground: a standing robot
// never flies, so a check that asks for flight fails and one that allows none holds.
TEST(Runner, AirborneFractionCountsTicksWithNoFootDown) {
  const RunMetrics flies = run({"duration_s=2.5", "expect.windows[0].to_s=2.5", "expect.windows[0].airborne_fraction=[0.3, 1]"});
  ASSERT_EQ(flies.windows.size(), 1u);
  EXPECT_DOUBLE_EQ(flies.windows[0].airborne_fraction, 0.0);
  EXPECT_FALSE(flies.passed);
  bool saw = false;
  for (const CheckResult& c : flies.checks)
    if (c.name == "windows[0].airborne_fraction") {
      saw = true;
      EXPECT_FALSE(c.passed);
    }
  EXPECT_TRUE(saw);
  const RunMetrics grounded = run({"duration_s=2.5", "expect.windows[0].to_s=2.5", "expect.windows[0].airborne_fraction=[0, 0.01]"});
  EXPECT_TRUE(grounded.passed);
  EXPECT_EQ(summary_json(grounded)["windows"][0]["airborne_fraction"], 0.0);
}

TEST(Runner, ChecksReportValuesAndFailures) {
  const RunMetrics r = run({"duration_s=2.5", "expect.windows[0].to_s=2.5", "expect.max_x_m=-1",
                            "expect.final_yaw_deg=[-1, 1]"});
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
  EXPECT_EQ(summary_json(r)["expect"]["passed"], false);
}

TEST(Runner, WritesTheOutputsSeparately) {
  const Scenario s = load_scenario(kStandUp, {"duration_s=1", "expect={}"});
  RunOptions o;
  o.log_hz = 100;
  const RunResult r = run_scenario(s, o);
  EXPECT_EQ(r.log.rows(), 100u);
  const std::string dir = temp_dir("outputs");
  EXPECT_FALSE(std::filesystem::exists(dir));  // the run itself writes nothing
  write_run_outputs(r, dir);
  for (const char* f : {"/log.csv", "/mpc_times.csv", "/summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f;
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["scenario"], "stand_up");
  EXPECT_EQ(j["completed"], true);
  EXPECT_EQ(j["mpc"]["solves"].get<std::size_t>(), r.metrics.mpc.solve_us.size());
  EXPECT_EQ(j["limits"]["joint_torque_limit_Nm"].get<double>(), r.metrics.joint_torque_limit_Nm);
}

// An unwritable summary.json (here a folder of that name) is an error naming the file, as is an
// output folder that cannot be created.
TEST(Runner, OutputWriteErrorsNameTheFile) {
  const RunResult r = run_scenario(load_scenario(kStandUp, {"duration_s=0.1", "expect={}"}), RunOptions{});
  const std::string dir = temp_dir("unwritable");
  std::filesystem::create_directories(dir + "/summary.json");
  try {
    write_run_outputs(r, dir);
    FAIL() << "no error for an unwritable summary.json";
  } catch (const RunOutputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/summary.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/file") << "x";
  try {
    write_run_outputs(r, dir + "/file/sub");
    FAIL() << "no error for an output folder under a file";
  } catch (const RunOutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the output folder " + dir + "/file/sub"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cmpc::scenario
