// The simulated robot: motor model (torque clamp, torque-speed line), pushes, sensors, terrain
// geometry against the terrain height query, divergence detection.
#include "cmpc/sim/simulation.hpp"

#include "cmpc/config/robot_file.hpp"
#include "cmpc/sim/mujoco_model.hpp"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "cmpc/control/standup.hpp"
#include "cmpc/robot/motor_model.hpp"
#include "cmpc/config/scenario_file.hpp"

namespace cmpc::sim {
namespace {

const std::string kRoot = CMPC_SOURCE_DIR;

RobotModel robot() { return load_robot_model(kRoot + "/robots/cheetah3.yaml"); }

SimulationOptions standing() {
  SimulationOptions o;
  o.initial_lying = false;
  o.sensor_noise_scale = 0.0;
  return o;
}

TEST(MotorModel, ClampsToTheTorqueLimit) {
  const RobotModel r = robot();
  EXPECT_DOUBLE_EQ(limit_joint_torque_Nm(r, kHip, 400.0, 0.0), 250.0);
  EXPECT_DOUBLE_EQ(limit_joint_torque_Nm(r, kKnee, -400.0, 0.0), -250.0);
  EXPECT_DOUBLE_EQ(limit_joint_torque_Nm(r, kAbad, 100.0, 0.0), 100.0);
  EXPECT_DOUBLE_EQ(limit_joint_torque_Nm(r, kAbad, std::nan(""), 0.0), 0.0);
}

TEST(MotorModel, TorqueFallsLinearlyToZeroAtTheSpeedLimit) {
  const RobotModel r = robot();
  const double stall = joint_stall_torque_Nm(r, kHip);
  EXPECT_NEAR(stall, 0.266 * 65.0 / 0.45 * 7.667, 1e-9);  // 294.6 N m
  EXPECT_NEAR(available_joint_torque_Nm(r, kHip, 10.5, 1.0), 0.5 * stall, 1e-9);
  EXPECT_NEAR(available_joint_torque_Nm(r, kHip, -10.5, -1.0), 0.5 * stall, 1e-9);
  EXPECT_DOUBLE_EQ(available_joint_torque_Nm(r, kHip, 21.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(available_joint_torque_Nm(r, kHip, 30.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(available_joint_torque_Nm(r, kHip, 10.5, -1.0), 250.0);  // braking
  EXPECT_NEAR(limit_joint_torque_Nm(r, kKnee, 400.0, 15.0), joint_stall_torque_Nm(r, kKnee) * (1.0 - 15.0 / 21.0), 1e-9);
  // the scenario's joint_velocity_limit_radps moves the no-load speed
  const RobotModel fast = with_actuator_limits(r, 250.0, 30.0);
  EXPECT_NEAR(available_joint_torque_Nm(fast, kHip, 15.0, 1.0), 0.5 * stall, 1e-9);
}

TEST(Simulation, AppliesTheClampedTorque) {
  Simulation sim(robot(), standing());
  Vec12 cmd = Vec12::Zero();
  cmd[joint_index(kFrontLeft, kKnee)] = 400.0;
  cmd[joint_index(kHindRight, kHip)] = -400.0;
  const Vec12 applied = sim.set_torques(cmd);
  EXPECT_DOUBLE_EQ(applied[joint_index(kFrontLeft, kKnee)], 250.0);
  EXPECT_DOUBLE_EQ(applied[joint_index(kHindRight, kHip)], -250.0);
  EXPECT_DOUBLE_EQ(sim.data()->ctrl[joint_index(kFrontLeft, kKnee)], 250.0);
  sim.tick();
  EXPECT_DOUBLE_EQ(sim.data()->actuator_force[joint_index(kFrontLeft, kKnee)], 250.0);
}

TEST(Simulation, TorqueFallsAtSpeed) {
  Simulation sim(robot(), standing());
  const int j = joint_index(kFrontRight, kHip);
  sim.data()->qvel[6 + j] = 15.0;  // joint moving at 15 rad/s, torque pushing the same way
  Vec12 cmd = Vec12::Zero();
  cmd[j] = 400.0;
  const double applied = sim.set_torques(cmd)[j];
  EXPECT_NEAR(applied, joint_stall_torque_Nm(sim.robot(), kHip) * (1.0 - 15.0 / 21.0), 1e-9);
  EXPECT_LT(applied, 100.0);
}

/// Holds the stance with the stand-up controller for `seconds`, pushing between push_from and
/// push_to; returns the trunk state at the end.
BodyState hold_and_push(double seconds, const Vec3& force, double push_from, double push_to) {
  const RobotModel r = robot();
  Simulation sim(r, standing());
  StandupController ctrl(r, StandupParams{});
  SensorReadings s;
  JointTorques tau;
  ControllerTelemetry tel;
  BodyState truth;
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
    sim.read_sensors(s);
    ctrl.tick(s, nullptr, OperatorCommand{}, tau, tel);
    sim.set_torques(tau.tau_Nm);
    const bool on = sim.time_s() >= push_from && sim.time_s() < push_to;
    sim.set_push(on ? force : Vec3::Zero(), Vec3::Zero());
    EXPECT_EQ(sim.tick(), TickStatus::kOk);
  }
  sim.true_state(truth);
  return truth;
}

TEST(Simulation, HoldsTheStanceAndAPushMovesTheBody) {
  const BodyState still = hold_and_push(0.6, Vec3::Zero(), 0.0, 0.0);
  EXPECT_NEAR(still.p_world_m.z(), 0.45, 0.01);
  EXPECT_LT(still.v_world_mps.norm(), 0.05);
  const BodyState pushed = hold_and_push(0.6, Vec3(0.0, 400.0, 0.0), 0.3, 0.4);
  EXPECT_GT(pushed.v_world_mps.y() - still.v_world_mps.y(), 0.1);  // 40 N s on 47 kg, partly resisted
  EXPECT_GT(pushed.p_world_m.y() - still.p_world_m.y(), 0.005);
}

TEST(Simulation, SensorsAtRestAndSeededNoise) {
  SimulationOptions o = standing();
  Simulation exact(robot(), o);
  StandupController hold(exact.robot(), StandupParams{});
  SensorReadings s;
  JointTorques tau;
  ControllerTelemetry tel;
  for (int k = 0; k < 300; ++k) {
    exact.read_sensors(s);
    hold.tick(s, nullptr, OperatorCommand{}, tau, tel);
    exact.set_torques(tau.tau_Nm);
    exact.tick();
  }
  exact.read_sensors(s);
  EXPECT_NEAR(s.accel_body_mps2.z(), 9.81, 0.5);  // specific force, +g at rest
  EXPECT_NEAR(s.imu_quat_body_to_world.w(), 1.0, 1e-4);
  o.sensor_noise_scale = 1.0;
  o.seed = 42;
  Simulation a(robot(), o), b(robot(), o);
  SensorReadings sa, sb;
  a.read_sensors(sa);
  b.read_sensors(sb);
  EXPECT_EQ(sa.q_rad, sb.q_rad);
  EXPECT_EQ(sa.gyro_body_radps, sb.gyro_body_radps);
  EXPECT_GT((sa.q_rad - a.true_q_rad()).norm(), 0.0);
  EXPECT_NEAR(sa.gyro_body_radps.x(), 0.002, 0.015);  // the yaml's bias plus noise
}

TEST(Simulation, HugeForceIsReportedAsDivergence) {
  Simulation sim(robot(), standing());
  sim.set_push(Vec3(0, 0, 1e30), Vec3::Zero());
  TickStatus status = TickStatus::kOk;
  for (int k = 0; k < 10 && status == TickStatus::kOk; ++k) status = sim.tick();
  EXPECT_EQ(status, TickStatus::kDiverged);
  // MuJoCo's own warning text reaches the run's warnings (summary.json), not stderr or stdin
  ASSERT_FALSE(sim.warnings().empty());
  EXPECT_NE(sim.warnings().front().find("QACC"), std::string::npos) << sim.warnings().front();
}

// MuJoCo's default handlers print and exit(1) on an error and print warnings: ours turn an error
// into an exception with MuJoCo's message and keep warnings for the run's summary.
TEST(MujocoHandlers, AnErrorThrowsWithItsMessageAndAWarningIsRecorded) {
  install_mujoco_handlers();
  take_mujoco_warnings();
  try {
    mju_error("broken model");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo error: broken model"), std::string::npos) << e.what();
  }
  mju_warning("odd contact");
  const std::vector<std::string> w = take_mujoco_warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "odd contact");
  EXPECT_TRUE(take_mujoco_warnings().empty());  // taken once
}

// Runs of `cmpc sweep --jobs N` step on threads of their own: a warning belongs to the thread (and
// so the simulation) that raised it, never to a run on another thread.
TEST(MujocoHandlers, AWarningStaysOnTheThreadThatRaisedIt) {
  install_mujoco_handlers();
  take_mujoco_warnings();
  mju_warning("raised on the main thread");
  std::vector<std::string> seen_by_other_thread{"not run"};
  std::vector<std::string> other_sim_warnings{"not run"};
  std::vector<std::string> other_threads_own;
  std::thread other([&] {
    seen_by_other_thread = take_mujoco_warnings();
    Simulation sim(robot(), standing());  // a run on this thread takes its warnings on each tick
    for (int k = 0; k < 10; ++k) sim.tick();
    other_sim_warnings = sim.warnings();
    mju_warning("raised on the other thread");
    other_threads_own = take_mujoco_warnings();
  });
  other.join();
  EXPECT_TRUE(seen_by_other_thread.empty());
  EXPECT_TRUE(other_sim_warnings.empty()) << other_sim_warnings.front();
  ASSERT_EQ(other_threads_own.size(), 1u);
  EXPECT_EQ(other_threads_own[0], "raised on the other thread");
  const std::vector<std::string> mine = take_mujoco_warnings();
  ASSERT_EQ(mine.size(), 1u);
  EXPECT_EQ(mine[0], "raised on the main thread");
}

TEST(MujocoHandlers, AnInvalidModelIsAnErrorNamingTheProblem) {
  try {
    load_model_from_xml("<mujoco><worldbody><body><geom type='sphere'/></body></worldbody></mujoco>");
    FAIL() << "a sphere without a size compiled";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot compile the MJCF model"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_model_from_xml("<mujoco><worldbody>"), MujocoError);
}

TEST(Simulation, GroundFrictionReachesTheFootContacts) {
  // MuJoCo takes the larger friction of two touching geoms: the feet must not keep their own
  // (higher) friction on mud
  for (const double mu : {0.35, 0.8}) {
    SimulationOptions o = standing();
    o.terrain.friction = mu;
    Simulation sim(robot(), o);
    for (int k = 0; k < 50; ++k) sim.tick();
    int foot_contacts = 0;
    for (int i = 0; i < sim.data()->ncon; ++i) {
      EXPECT_NEAR(sim.data()->contact[i].friction[0], mu, 1e-12);
      ++foot_contacts;
    }
    EXPECT_GE(foot_contacts, 4);
  }
}

TEST(Simulation, APushAwayFromTheComTurnsTheTrunk) {
  // 400 N sideways for 50 ms, at the COM and at the nose (0.3 m ahead): only the second yaws
  auto yaw_rate_after = [](const Vec3& point_body_m) {
    Simulation sim(robot(), standing());
    sim.set_push(Vec3(0.0, 400.0, 0.0), point_body_m);
    for (int k = 0; k < 50; ++k) sim.tick();
    BodyState s;
    sim.true_state(s);
    return s.omega_world_radps.z();
  };
  const double at_com = yaw_rate_after(Vec3::Zero());
  const double at_nose = yaw_rate_after(Vec3(0.3, 0.0, 0.0));
  EXPECT_LT(std::abs(at_com), 0.2);
  EXPECT_GT(at_nose, 1.0);  // 120 N m on a ~2.3 kg m^2 trunk for 50 ms, partly resisted by the feet
}

TEST(Simulation, LooseDebrisIsFreeAndFixedDebrisIsNot) {
  auto joints_with = [](bool loose) {
    SimulationOptions o = standing();
    TerrainFeature d;
    d.type = TerrainFeatureType::kDebris;
    d.count = 7;
    d.region_m = {1.0, 2.0, -0.5, 0.5};
    d.seed = 3;
    d.loose = loose;
    o.terrain.features.push_back(d);
    Simulation sim(robot(), o);
    int free_joints = 0;
    for (int j = 0; j < sim.model()->njnt; ++j) free_joints += sim.model()->jnt_type[j] == mjJNT_FREE;
    return free_joints;
  };
  EXPECT_EQ(joints_with(false), 1);     // the trunk only
  EXPECT_EQ(joints_with(true), 1 + 7);  // and every loose box
}

/// Terrain query vs a ray cast into the MuJoCo geometry at many points.
void expect_terrain_matches_rays(const TerrainSpec& spec, double x0, double x1, double y0, double y1, double tol) {
  SimulationOptions o = standing();
  o.terrain = spec;
  Simulation sim(robot(), o);
  int probes = 0;
  for (double x = x0; x <= x1; x += 0.0731)
    for (double y = y0; y <= y1; y += 0.0917) {
      const double ray = sim.ray_height(x, y);
      const double query = sim.terrain().height(x, y);
      ASSERT_FALSE(std::isnan(ray)) << x << " " << y;
      EXPECT_NEAR(ray, query, tol) << "at x=" << x << " y=" << y;
      ++probes;
    }
  EXPECT_GT(probes, 100);
}

TEST(Terrain, StairsWithDescentMatchTheirDescription) {
  TerrainSpec spec;
  TerrainFeature stairs;
  stairs.type = TerrainFeatureType::kStairs;
  stairs.steps = 4;
  stairs.rise_m = 0.17;
  stairs.run_m = 0.30;
  stairs.start_x_m = 1.5;
  stairs.width_m = 1.5;
  stairs.descend = true;
  spec.features.push_back(stairs);
  const Terrain t(spec);
  EXPECT_DOUBLE_EQ(t.height(1.4, 0.0), 0.0);
  EXPECT_NEAR(t.height(1.6, 0.0), 0.17, 1e-12);
  EXPECT_NEAR(t.height(1.5 + 0.3 * 2 + 0.1, 0.0), 0.51, 1e-12);
  EXPECT_NEAR(t.height(1.5 + 0.9 + 0.5, 0.3), 0.68, 1e-12);   // top landing (1 m)
  EXPECT_NEAR(t.height(1.5 + 0.9 + 1.0 + 0.1, 0.0), 0.51, 1e-12);  // first step down
  EXPECT_DOUBLE_EQ(t.height(1.5 + 0.9 + 1.0 + 1.3, 0.0), 0.0);  // back on the ground
  EXPECT_DOUBLE_EQ(t.height(2.0, 0.8), 0.0);                     // outside width_m
  expect_terrain_matches_rays(spec, -0.5, 5.5, -1.0, 1.0, 1e-6);
}

TEST(Terrain, SlopeThenStairsStartFromTheReachedHeight) {
  TerrainSpec spec;
  TerrainFeature slope;
  slope.type = TerrainFeatureType::kSlope;
  slope.angle_deg = 10.0;
  slope.start_x_m = 1.0;
  slope.length_m = 2.0;
  TerrainFeature stairs;
  stairs.type = TerrainFeatureType::kStairs;
  stairs.steps = 2;
  stairs.rise_m = 0.1;
  stairs.run_m = 0.3;
  stairs.start_x_m = 4.0;
  spec.features = {slope, stairs};
  const Terrain t(spec);
  const double top = 2.0 * std::tan(10.0 * M_PI / 180.0);
  EXPECT_NEAR(t.height(2.0, 0.0), 0.5 * top, 1e-12);
  EXPECT_NEAR(t.height(3.5, 0.0), top, 1e-12);
  EXPECT_NEAR(t.height(4.1, 0.0), top + 0.1, 1e-12);
  EXPECT_NEAR(t.height(9.0, 0.0), top + 0.2, 1e-12);
  expect_terrain_matches_rays(spec, 0.0, 6.0, -1.0, 1.0, 1e-6);
}

TEST(Terrain, DescendingSlopeLowersTheFloor) {
  TerrainSpec spec;
  TerrainFeature slope;
  slope.type = TerrainFeatureType::kSlope;
  slope.angle_deg = -8.0;
  slope.start_x_m = 1.0;
  slope.length_m = 2.0;
  slope.width_m = 3.0;
  spec.features = {slope};
  const Terrain t(spec);
  EXPECT_LT(t.height(4.0, 0.0), -0.2);
  EXPECT_DOUBLE_EQ(t.height(4.0, 2.0), 0.0);
  expect_terrain_matches_rays(spec, -0.5, 4.5, -2.5, 2.5, 1e-6);
}

TEST(Terrain, RoughAndDebrisMatchTheGeometry) {
  TerrainSpec spec;
  TerrainFeature rough;
  rough.type = TerrainFeatureType::kRough;
  rough.amplitude_m = 0.04;
  rough.region_m = {1.0, 3.0, -1.0, 0.5};
  rough.seed = 4;
  TerrainFeature debris;
  debris.type = TerrainFeatureType::kDebris;
  debris.count = 10;
  debris.region_m = {4.0, 5.0, -0.5, 0.5};
  debris.seed = 3;
  spec.features = {rough, debris};
  const Terrain t(spec);
  double max_h = 0.0;
  for (double x = 1.0; x < 3.0; x += 0.01) max_h = std::max(max_h, t.height(x, -0.3));
  EXPECT_GT(max_h, 0.01);
  EXPECT_LE(max_h, 0.04 + 1e-9);
  // the heightfield is a triangulation of the same samples: close to the bilinear query
  expect_terrain_matches_rays(spec, 0.8, 3.2, -1.2, 0.7, 2e-3);
  ASSERT_EQ(t.debris().size(), 10u);
  SimulationOptions o = standing();
  o.terrain = spec;
  Simulation sim(robot(), o);
  for (const DebrisBox& b : t.debris()) {
    EXPECT_NEAR(sim.ray_height(b.center_m[0], b.center_m[1]), t.height(b.center_m[0], b.center_m[1]), 1e-6);
    EXPECT_GE(2 * b.half_size_m[0], 0.03 - 1e-12);
    EXPECT_LE(2 * b.half_size_m[0], 0.10 + 1e-12);
  }
  // same seed, same terrain
  const Terrain again(spec);
  EXPECT_EQ(again.debris()[3].center_m, t.debris()[3].center_m);
  EXPECT_EQ(again.rough_patches()[0].data, t.rough_patches()[0].data);
}

TEST(Terrain, StairsScenarioProbes) {
  const scenario::Scenario sc = scenario::load_scenario(kRoot + "/scenarios/stand_near_terrain.yaml");
  SimulationOptions o = standing();
  o.terrain = sc.terrain;
  Simulation sim(robot(), o);
  // stairs from x = 1.2: 4 steps of 0.15 x 0.3, a 0.6 m landing, then down
  EXPECT_NEAR(sim.ray_height(1.0, 0.0), 0.0, 1e-9);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(sim.ray_height(1.2 + 0.3 * k + 0.15, 0.2), 0.15 * (k + 1), 1e-6) << k;
  EXPECT_NEAR(sim.ray_height(1.2 + 0.9 + 0.5, -0.3), 0.6, 1e-6);
  EXPECT_NEAR(sim.ray_height(1.2 + 0.9 + 0.6 + 0.15, 0.0), 0.45, 1e-6);
  EXPECT_NEAR(sim.ray_height(1.2 + 0.9 + 0.6 + 1.05, 0.0), 0.0, 1e-6);
  EXPECT_NEAR(sim.ray_height(1.5, 1.0), 0.0, 1e-9);  // beyond width_m
}

}  // namespace
}  // namespace cmpc::sim
