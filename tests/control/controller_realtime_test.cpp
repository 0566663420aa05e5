// Real-time safety of the 1 kHz loop: no heap allocation inside LocomotionController::tick()
// (stand-up, stand, trot, MPC updates, gait changes), and finite torques within limits.
#include <gtest/gtest.h>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/locomotion_controller.hpp"
#include "cmpc/control/standup.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/sim/simulation.hpp"
#include "support/allocation_counter.hpp"

namespace cmpc {
namespace {

const std::string kSource = CMPC_SOURCE_DIR;

TEST(ControllerRealtime, NoAllocationInTenThousandTicksOfATrot) {
  const RobotModel robot = load_robot_model(kSource + "/robots/cheetah3.yaml");
  const ControllerConfig config = load_controller_config(kSource + "/config");
  sim::SimulationOptions options;
  options.initial_lying = true;
  sim::Simulation simulation(robot, options);
  LocomotionController controller(robot, config, std::make_unique<StandupController>(robot, StandupParams{}));
  SensorReadings sensors;
  BodyState truth;
  JointTorques torques;
  ControllerTelemetry telemetry;
  OperatorCommand command;
  int mpc_updates = 0;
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
    controller.tick(sensors, &truth, command, torques, telemetry);
    if (counted) counter.pause();
    if (counted && telemetry.mpc_solved_this_tick) ++mpc_updates;
    ASSERT_TRUE(torques.tau_Nm.allFinite()) << "t = " << t;
    ASSERT_LE(torques.tau_Nm.cwiseAbs().maxCoeff(), robot.joint_torque_limit_Nm + 1e-9);
    simulation.set_torques(torques.tau_Nm);
    ASSERT_EQ(simulation.tick(), sim::TickStatus::kOk);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(mpc_updates, 400);           // the MPC really ran inside the counted ticks
  EXPECT_GT(truth.p_world_m.head<2>().norm(), 3.0);  // and the robot really trotted
}

TEST(ControllerRealtime, MpcUpdateDoesNotAllocate) {
  MpcParams p = default_mpc_params();
  p.horizon = 16;
  p.dt_s = 0.03;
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
