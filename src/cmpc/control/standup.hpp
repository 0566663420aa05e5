#pragma once
// The start-up controller: from lying on the ground (legs folded, trunk resting) to the nominal
// stance, smoothly in joint space, then holding it. Not part of the paper (Cheetah 3 stands up
// before the MPC starts); the locomotion controller embeds it for the first seconds of a run.
//
// Each leg tracks q_des(t) = q0 + s(t) (q_nom - q0), with q0 the joint angles measured on the
// first tick, q_nom the nominal stance from inverse kinematics, s the quintic smoothstep over
// duration_s, by a joint PD with a gravity feed-forward:
//   tau = Kp (q_des - q) + Kd (dq_des - dq) + G(q) + s J^T (m g_body / 4)
// (G: the leg's own gravity torques, eq. 2's G_i; the last term carries a quarter of the robot's
// weight, ramped in with s). Starting within 0.05 rad of the stance (`initial: standing`) it holds
// at once (s = 1, finished). No allocation, I/O or exceptions in tick().
#include "cmpc/control/io.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

struct StandupParams {
  double duration_s = 1.5;           ///< rise time
  double kp_Nm_per_rad = 400.0;      ///< joint stiffness
  double kd_Nms_per_rad = 12.0;      ///< joint damping
  bool weight_feedforward = true;    ///< the J^T (m g / 4) term
};

class StandupController final : public Controller {
 public:
  StandupController(const RobotModel& robot, const StandupParams& params);

  /// See the header comment. Sets telemetry.standing_up while rising, gait = stand, the
  /// estimate (ground truth when given, else IMU orientation and leg-kinematics height).
  void tick(const SensorReadings& sensors, const BodyState* ground_truth, const OperatorCommand& command,
            JointTorques& torques, ControllerTelemetry& telemetry) override;

  /// Restarts the rise from the joint angles measured on the next tick.
  void reset() { started_ = false; }
  /// True once the rise is complete (the controller then holds the stance).
  bool finished() const { return finished_; }
  /// Rise progress in [0, 1].
  double progress() const { return progress_; }
  const StandupParams& params() const { return params_; }

 private:
  void fill_estimate(const SensorReadings& sensors, const BodyState* ground_truth, ControllerTelemetry& t) const;

  const RobotModel robot_;  // a copy: the controller owns its model
  StandupParams params_;
  std::array<Vec3, kNumLegs> q_nominal_{};
  Vec12 q_start_ = Vec12::Zero();
  double t_start_s_ = 0.0;
  double progress_ = 0.0;
  bool started_ = false;
  bool finished_ = false;
  bool already_standing_ = false;  ///< started within kAlreadyStanding_rad of the stance
  static constexpr double kAlreadyStanding_rad = 0.05;
};

}  // namespace cmpc
