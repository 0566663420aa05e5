// Real-time safety of the 1 kHz loop: no heap allocation (operator new or the C allocator) inside
// a controller tick (stand-up, stand, trot, MPC updates, gait changes), with ground truth and on
// the real sensor path (the Kalman estimator), and finite torques within limits.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/control/locomotion_controller.hpp"
#include "cmpc/control/standup.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/sim/simulation.hpp"
#include "support/allocation_counter.hpp"
#include "support/production_config.hpp"

namespace cmpc {
namespace {

const std::string kSource = CMPC_SOURCE_DIR;

// The counter itself: operator new and the C allocator (Eigen's dynamic matrices) are seen.
TEST(ControllerRealtime, AllocationCounterSeesNewMallocAndEigen) {
  test::AllocationCounter counter;
  int* volatile p3 = new int(3);  // volatile: the new/delete pair cannot be elided
  delete p3;
  EXPECT_EQ(counter.count(), 1);
  if (!test::AllocationCounter::counts_malloc())
    GTEST_SKIP() << "AddressSanitizer owns malloc: only operator new is counted in this build";
  const long before = counter.malloc_count();
  {
    Eigen::VectorXd v(100);
    v.setOnes();
    EXPECT_EQ(v.sum(), 100.0);
  }
  void* p = std::calloc(4, 8);
  p = std::realloc(p, 64);
  std::free(p);
  void* q = nullptr;
  EXPECT_EQ(posix_memalign(&q, 64, 128), 0);
  std::free(q);
  EXPECT_EQ(counter.malloc_count() - before, 4);
  counter.pause();
  std::free(std::malloc(8));
  EXPECT_EQ(counter.malloc_count() - before, 4);
}

struct TrotCounts {
  long news = 0, mallocs = 0;
  int mpc_updates = 0;
  double distance_m = 0.0;
};

/// 12,000 ticks from lying: stand-up, stand, trot at 1 m/s, a turn, a change to the flying
/// trot; allocations are counted inside controller.tick only, over the last 10,000 ticks.
void counted_trot(Controller& controller, const RobotModel& robot, bool pass_ground_truth, TrotCounts& out) {
  sim::SimulationOptions options;
  options.initial_lying = true;
  sim::Simulation simulation(robot, options);
  SensorReadings sensors;
  BodyState truth;
  JointTorques torques;
  ControllerTelemetry telemetry;
  OperatorCommand command;
  test::AllocationCounter counter;
  counter.pause();
  for (int i = 0; i < 12000; ++i) {
    const double t = i * 0.001;
    command.gait = t < 2.0 ? GaitId::kStand : (t < 9.0 ? GaitId::kTrot : GaitId::kFlyingTrot);
    command.vx_mps = t > 2.5 ? 1.0 : 0.0;
    command.yaw_rate_radps = t > 6.0 ? 0.5 : 0.0;
    simulation.read_sensors(sensors);
    simulation.true_state(truth);
    const bool counted = i >= 2000;  // the last 10,000 ticks: stand, trot, turn, gait change
    if (counted) counter.resume();
    controller.tick(sensors, pass_ground_truth ? &truth : nullptr, command, torques, telemetry);
    if (counted) counter.pause();
    if (counted && telemetry.mpc_solved_this_tick) ++out.mpc_updates;
    ASSERT_TRUE(torques.tau_Nm.allFinite()) << "t = " << t;
    ASSERT_LE(torques.tau_Nm.cwiseAbs().maxCoeff(), robot.joint_torque_limit_Nm.maxCoeff() + 1e-9);
    ASSERT_FALSE(telemetry.safe_mode) << "t = " << t;
    simulation.set_torques(torques.tau_Nm);
    ASSERT_EQ(simulation.tick(), sim::TickStatus::kOk);
  }
  out.news = counter.count();
  out.mallocs = counter.malloc_count();
  out.distance_m = truth.p_world_m.head<2>().norm();
}

/// The locomotion controller (ground truth in) over counted_trot: no allocation, the MPC ran, the robot trotted.
void expect_an_allocation_free_trot(const ControllerConfig& config) {
  const RobotModel robot = load_robot_model(kSource + "/robots/cheetah3.yaml");
  LocomotionController controller(robot, config, std::make_unique<StandupController>(robot, StandupParams{}),
                                  sim::kTickPeriod_s);
  TrotCounts c;
  counted_trot(controller, robot, true, c);
  EXPECT_EQ(c.news, 0);
  EXPECT_EQ(c.mallocs, 0);
  EXPECT_GT(c.mpc_updates, 400);  // the MPC really ran inside the counted ticks
  EXPECT_GT(c.distance_m, 3.0);   // and the robot really trotted
}

TEST(ControllerRealtime, NoAllocationInTenThousandTicksOfATrot) {
  expect_an_allocation_free_trot(load_controller_config(kSource + "/config"));
}

// The same with the contact observer's gravity from the accelerometer (Go2's setting).
TEST(ControllerRealtime, NoAllocationWithTheObserverGravityFromTheAccelerometer) {
  ControllerConfig config = load_controller_config(kSource + "/config");
  config.contact.observer_gravity_filter_s = 0.005;
  expect_an_allocation_free_trot(config);
}

// The controller a scenario runs (make_controller: safety guard, locomotion, stand-up) on the
// real sensor path (`estimator: kalman`: no ground truth, the state estimator runs every tick).
TEST(ControllerRealtime, NoAllocationInTenThousandTicksOfATrotWithTheKalmanEstimator) {
  const RobotModel robot = load_robot_model(kSource + "/robots/cheetah3.yaml");
  ControllerSetup setup;
  setup.robot = &robot;
  setup.config_dir = kSource + "/config";
  setup.estimator = EstimatorChoice::kKalman;
  setup.starts_lying = true;
  std::unique_ptr<Controller> controller = make_controller(setup);
  TrotCounts c;
  counted_trot(*controller, robot, false, c);
  EXPECT_EQ(c.news, 0);
  EXPECT_EQ(c.mallocs, 0) << (test::AllocationCounter::counts_malloc() ? "" : "(not counted under ASan)");
  EXPECT_GT(c.mpc_updates, 400);
  EXPECT_GT(c.distance_m, 3.0);
}

TEST(ControllerRealtime, MpcUpdateDoesNotAllocate) {
  const MpcParams p = test::production_mpc_params(16, 0.03);
  ConvexMpc mpc(p);
  MpcInput in;
  in.x0 = make_srbd_state(Vec3(0.05, -0.02, 0.1), Vec3(0, 0, 0.43), Vec3(0.1, 0, 0), Vec3(0.5, 0, 0), 9.8);
  for (int n = 0; n < p.horizon; ++n) {
    in.x_ref[n] = make_srbd_state(Vec3(0, 0, 0.1), Vec3(0.02 * n, 0, 0.45), Vec3::Zero(), Vec3(0.5, 0, 0), 9.8);
    for (int leg = 0; leg < 4; ++leg) {
      in.contacts[n][leg] = ((n / 4) % 2 == 0) == (leg == 0 || leg == 3);
      in.r_world_m[n][leg] = Vec3(0.3 * leg_front_sign(leg), 0.15 * leg_side_sign(leg), -0.45);
    }
  }
  mpc.update(in);  // warm-up
  test::AllocationCounter counter;
  for (int i = 0; i < 50; ++i) {
    in.x0[kVel] = 0.5 + 0.01 * i;
    ASSERT_EQ(mpc.update(in).info.status, MpcStatus::kOk);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace cmpc
