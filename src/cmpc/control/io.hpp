#pragma once
// What crosses the boundary between the robot (simulated or real) and the controller, once per
// 1 kHz tick. Plain data, fixed size, no allocation. The controller never sees the simulator:
// it gets SensorReadings (what a real Cheetah 3 measures) and, only when a scenario allows it
// (`estimator: ground_truth`), the true BodyState.
#include <array>
#include <cstdint>

#include "cmpc/gait/gait_id.hpp"
#include "cmpc/math/types.hpp"

namespace cmpc {

/// Joint index of (leg, joint) in every 12-vector: leg * 3 + {0 ab/ad, 1 hip, 2 knee}.
inline constexpr int joint_index(int leg, int joint) { return leg * kJointsPerLeg + joint; }

/// Proprioceptive sensors: joint encoders and an IMU on the trunk.
struct SensorReadings {
  double t_s = 0.0;                      ///< time of the sample
  Vec12 q_rad = Vec12::Zero();           ///< joint positions (encoders)
  Vec12 dq_radps = Vec12::Zero();        ///< joint velocities
  Quat imu_quat_body_to_world = Quat::Identity();  ///< orientation estimate of the IMU
  Vec3 gyro_body_radps = Vec3::Zero();   ///< angular velocity, body frame
  Vec3 accel_body_mps2 = Vec3::Zero();   ///< specific force (a - g), body frame; +9.81 z at rest
  bool imu_valid = true;                 ///< false when the IMU sample was lost
};

/// Trunk state (ground truth or estimate). Position of the trunk frame origin (its COM).
struct BodyState {
  Vec3 p_world_m = Vec3::Zero();
  Vec3 v_world_mps = Vec3::Zero();
  Mat3 R_body_to_world = Mat3::Identity();
  Vec3 rpy_rad = Vec3::Zero();           ///< Z-Y-X Euler angles [roll, pitch, yaw], eq. (8)
  Vec3 omega_world_radps = Vec3::Zero(); ///< angular velocity, world frame
};

/// The operator's command (scenario file, keyboard, gamepad). Velocities in the heading frame.
struct OperatorCommand {
  GaitId gait = GaitId::kStand;
  double vx_mps = 0.0;           ///< forward, heading frame
  double vy_mps = 0.0;           ///< left, heading frame
  double yaw_rate_radps = 0.0;   ///< about world z
  double body_height_m = 0.45;   ///< trunk COM height above the ground
  double swing_height_m = 0.10;  ///< apex of the swing foot above its lift-off/touch-down line
  double stance_width_m = 0.0;   ///< left-right foot spacing; 0 = the robot's nominal
};

/// Torques for the 12 joints, in joint_index order.
struct JointTorques {
  Vec12 tau_Nm = Vec12::Zero();
};

/// Events counted by the safety guard (src/cmpc/control/safety.hpp) since the start of the run.
struct SafetyCounters {
  int nonfinite_ticks = 0;     ///< ticks with a NaN or infinite sensor value (rejected, held)
  int out_of_range_ticks = 0;  ///< ticks with a joint reading out of range (rejected, held)
  int imu_lost_ticks = 0;      ///< ticks with a lost or implausible IMU sample (held)
  int held_ticks = 0;          ///< ticks that ran on (partly) held readings
  int torque_nonfinite = 0;    ///< non-finite torques replaced by 0
  int torque_clamped = 0;      ///< torques clamped to the joint limit
  int safe_mode_reason = 0;    ///< 0 none, 1 sensor fault persisted, 2 MPC faults persisted
};

/// What the controller reports each tick, for the log and the viewer.
struct ControllerTelemetry {
  std::array<bool, kNumLegs> contact_scheduled{};   ///< the gait schedules stance
  std::array<bool, kNumLegs> touchdown_detected{};  ///< contact detected (proprioception)
  std::array<Vec3, kNumLegs> f_world_N{};           ///< MPC force per foot (0 in swing)
  std::array<Vec3, kNumLegs> foothold_world_m{};    ///< planned footholds
  BodyState estimate;                               ///< the state the controller used
  GaitId gait = GaitId::kStand;                     ///< the gait running now
  double mpc_solve_us = 0.0;   ///< last MPC update time (0 on ticks without an update)
  bool mpc_solved_this_tick = false;
  int mpc_status = 0;          ///< MpcStatus of the latest update (0 ok)
  int mpc_qp_status = 0;       ///< QpStatus of the latest update's QP (0 optimal, 1 infeasible, 2 iteration limit)
  bool mpc_fault = false;      ///< the latest update failed or overran: the previous plan, shifted, is used
  int mpc_consecutive_faults = 0;  ///< failed or overrun updates in a row (0 after a good one)
  int mpc_overruns = 0;        ///< updates slower than their time budget, since the start
  int mpc_qp_failures = 0;     ///< updates whose QP failed (or whose input was invalid), since the start
  bool standing_up = false;    ///< the start-up controller is running
  bool safe_mode = false;      ///< damping-only fallback
  SafetyCounters safety;       ///< filled by the safety guard
};

/// A controller: called once per 1 kHz tick. Implementations must not allocate, throw or do I/O
/// inside tick().
class Controller {
 public:
  virtual ~Controller() = default;
  /// ground_truth is nullptr unless the scenario runs with `estimator: ground_truth`.
  virtual void tick(const SensorReadings& sensors, const BodyState* ground_truth,
                    const OperatorCommand& command, JointTorques& torques,
                    ControllerTelemetry& telemetry) = 0;
};

}  // namespace cmpc
