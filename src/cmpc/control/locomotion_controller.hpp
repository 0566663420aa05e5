#pragma once
// The locomotion controller of the paper (Fig. 2): at 1 kHz it schedules the gait, plans
// footholds and swing trajectories and runs the leg controllers; every mpc_update_period_s it
// re-plans the ground reaction forces with the convex MPC. A start-up controller (joint space)
// brings the robot from lying to standing first, then hands over.
//
// tick() is a script of the pipeline stages (like mj_forwardSkip):
//   estimate -> leg models -> command filter -> gait -> contact state -> ground height
//   -> footholds -> MPC (when due) -> stance torques (eq. 4) / swing torques (eqs. 1-3) -> limits
// It never allocates, throws or does I/O: everything is sized in the constructor.
#include <array>
#include <memory>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/io.hpp"
#include "cmpc/estimate/contact_detector.hpp"
#include "cmpc/estimate/state_estimator.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/plan/reference.hpp"
#include "cmpc/robot/leg_model.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// Per-leg state over time.
struct LegState {
  bool contact = true;            ///< the controller treats the foot as on the ground
  bool touchdown_detected = false;///< contact came from detection (early or late touch-down)
  Vec3 p_liftoff_world_m = Vec3::Zero();
  Vec3 foothold_world_m = Vec3::Zero();
  double late_reach_m = 0.0;      ///< how far below the foothold a late foot is reaching
  double force_missing_s = 0.0;   ///< how long the ground has not pushed back on this stance foot
  Vec3 tau_prev_Nm = Vec3::Zero();
  Vec3 dq_radps = Vec3::Zero();
  ContactObserver observer;
  LegDynamics dyn;
  Vec3 p_foot_world_m = Vec3::Zero();
};

class LocomotionController final : public Controller {
 public:
  /// `startup` runs first (it reports telemetry.standing_up while rising) and may be null when
  /// the robot starts standing. Throws std::invalid_argument on invalid configuration.
  LocomotionController(const RobotModel& robot, const ControllerConfig& config, std::unique_ptr<Controller> startup);

  void tick(const SensorReadings& sensors, const BodyState* ground_truth, const OperatorCommand& command,
            JointTorques& torques, ControllerTelemetry& telemetry) override;

  const LegState& leg(int i) const { return legs_[i]; }
  const MpcOutput* last_mpc() const { return last_mpc_; }
  /// Wall time an MPC update may take. A slower update is an overrun: counted, and treated like
  /// a failed one (the previous plan, shifted, is used). 0 (the default): overruns of the MPC
  /// update period are only counted (in simulation the clock waits for the solve).
  void set_mpc_time_budget_us(double budget_us) { mpc_time_budget_us_ = budget_us; }
  /// Fault injection (tests, `faults.infeasible_qp_*` controller overrides): the QPs of `count`
  /// MPC updates, from update number `first_update` on (0-based, as mpc_updates() counts), are
  /// made infeasible (ConvexMpc::make_next_qp_infeasible), so the solver reports kInfeasible.
  void inject_infeasible_qps(long first_update, long count) {
    infeasible_first_update_ = first_update;
    infeasible_updates_ = count;
  }
  /// MPC updates run so far.
  long mpc_updates() const { return mpc_updates_; }

 private:
  void begin_locomotion(const BodyState& state);
  void filter_command(const OperatorCommand& command, double dt_s);
  void integrate_position_target(const BodyState& state, double dt_s);
  void update_leg_models(const SensorReadings& sensors, const BodyState& state);
  void update_contacts(double dt_s);
  void update_ground_height(double dt_s);
  BodyMotionCommand motion_command() const;
  void plan_footholds(const BodyState& state);
  void run_mpc(const BodyState& state);
  void hold_previous_plan();
  void leg_torques(const BodyState& state, JointTorques& torques);
  void fill_telemetry(const BodyState& state, ControllerTelemetry& telemetry) const;

  RobotModel robot_;
  ControllerConfig config_;
  std::unique_ptr<Controller> startup_;
  bool locomotion_ = false;
  GaitScheduler scheduler_;
  std::array<std::unique_ptr<ConvexMpc>, kNumGaits> mpcs_{};
  MpcInput mpc_input_;
  const MpcOutput* last_mpc_ = nullptr;
  std::array<Vec3, kNumLegs> f_cmd_world_N_{};
  GaitId mpc_gait_ = GaitId::kStand;
  StateEstimator estimator_;        ///< `estimator: kalman` (unused with ground truth)
  std::array<LegState, kNumLegs> legs_{};
  OperatorCommand command_;         ///< rate-limited command
  double ground_z_m_ = 0.0;
  double ground_slope_ = 0.0;  ///< dz/dx of the felt ground along the heading
  Eigen::Vector2d p_target_xy_m_ = Eigen::Vector2d::Zero();
  double time_since_mpc_s_ = 1e9;
  double mpc_solve_us_ = 0.0;
  bool mpc_ran_ = false;
  bool replan_pending_ = false;  ///< a foot touched down or lifted off since the last update
  BodyState state_;
  // MPC faults (a failed QP, an overrun): the last good plan's forces, followed in time.
  std::array<std::array<Vec3, kNumLegs>, kMaxHorizon> plan_forces_world_N_{};
  int plan_steps_ = 0;              ///< steps of the last good plan (0: none yet)
  double plan_dt_s_ = 0.0;
  double time_since_plan_s_ = 0.0;  ///< since the last good update
  double mpc_time_budget_us_ = 0.0;
  MpcStatus mpc_status_ = MpcStatus::kOk;
  QpStatus mpc_qp_status_ = QpStatus::kOptimal;
  bool mpc_fault_ = false;
  int mpc_consecutive_faults_ = 0, mpc_overruns_ = 0, mpc_qp_failures_ = 0;
  long mpc_updates_ = 0;
  long infeasible_first_update_ = -1, infeasible_updates_ = 0;  ///< fault injection
};

}  // namespace cmpc
