#pragma once
// The controller interface, once per 1 kHz tick, and what it reports. Plain data, fixed size, no
// allocation. The controller never sees the simulator: it gets SensorReadings (what a real
// Cheetah 3 measures) and, only when a scenario allows it (`estimator: ground_truth`), the true
// BodyState; those types and the operator's command live on the ground floor (src/cmpc/common).
#include <array>
#include <cstdint>

#include "cmpc/common/gait_id.hpp"
#include "cmpc/common/operator_command.hpp"
#include "cmpc/common/robot_io.hpp"
#include "cmpc/math/types.hpp"
#include "cmpc/mpc/mpc_status.hpp"
#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

/// Events counted by the safety guard (src/cmpc/control/safety.hpp) since the start of the run.
struct SafetyCounters {
  int nonfinite_ticks = 0;     ///< ticks with a NaN or infinite sensor value (rejected, held)
  int out_of_range_ticks = 0;  ///< ticks with a joint reading out of range (rejected, held)
  int imu_lost_ticks = 0;      ///< ticks with a lost or implausible IMU sample (held)
  int held_ticks = 0;          ///< ticks that ran on (partly) held readings
  int rejected_ticks = 0;      ///< ticks whose newest message was rejected by the bridge (CRC; held)
  int stale_ticks = 0;         ///< ticks whose readings were older than the bridge's age limit
  int torque_nonfinite = 0;    ///< non-finite torques replaced by 0
  int torque_clamped = 0;      ///< torques clamped to the joint limit
  int safe_mode_reason = 0;    ///< 0 none, 1 sensor fault persisted, 2 MPC faults persisted, 3 stale sensors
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
  MpcStatus mpc_status = MpcStatus::kOk;      ///< status of the latest update (the log writes it as an integer)
  QpStatus mpc_qp_status = QpStatus::kOptimal; ///< status of the latest update's QP
  bool mpc_fault = false;      ///< the latest update failed or overran: the previous plan, shifted, is used
  int mpc_consecutive_faults = 0;  ///< failed or overrun updates in a row (0 after a good one)
  int mpc_overruns = 0;        ///< updates slower than their time budget, since the start
  int mpc_qp_failures = 0;     ///< updates whose QP failed (or whose input was invalid), since the start
  double friction_mu = 0.0;    ///< the MPC's friction coefficient now (the felt ground's, estimate/friction_estimate.hpp)
  long friction_slips = 0;     ///< stance-foot slips felt since the start
  /// The transition guard (control/transition_guard.hpp): what it did this tick (GuardFlag bits),
  /// the gait it requests and the velocity command it shaped (the one the command filter follows).
  std::uint32_t guard_flags = 0;
  GaitId guard_gait = GaitId::kStand;
  double guard_vx_mps = 0.0;
  double guard_vy_mps = 0.0;
  double guard_yaw_rate_radps = 0.0;
  /// The push test's capture-point margin (m, < 0: outside the shrunk support polygon) while
  /// the stand runs; 0 otherwise.
  double capture_margin_m = 0.0;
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
