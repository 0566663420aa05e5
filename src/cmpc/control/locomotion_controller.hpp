#pragma once
// The locomotion controller of the paper (Fig. 2): at 1 kHz it schedules the gait, plans
// footholds and swing trajectories and runs the leg controllers; every mpc_update_period_s it
// re-plans the ground reaction forces with the convex MPC. A start-up controller (joint space)
// brings the robot from lying to standing first, then hands over.
//
// tick() is a script of the pipeline stages (like mj_forwardSkip):
//   estimate -> leg models -> transition guard (control/transition_guard.hpp) -> command filter (plan/command_filter.hpp) -> gait -> contact state
//   -> ground plane (estimate/ground_plane.hpp) -> footholds -> MPC when due, supervised
//   (control/mpc_supervisor.hpp) -> stance torques (eq. 4) / swing torques (eqs. 1-3) -> limits
// It never allocates, throws or does I/O: everything is sized in the constructor.
#include <array>
#include <memory>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/io.hpp"
#include "cmpc/control/mpc_supervisor.hpp"
#include "cmpc/control/transition_guard.hpp"
#include "cmpc/estimate/contact_detector.hpp"
#include "cmpc/estimate/ground_plane.hpp"
#include "cmpc/estimate/state_estimator.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/plan/command_filter.hpp"
#include "cmpc/plan/reference.hpp"
#include "cmpc/robot/leg_model.hpp"
#include "cmpc/estimate/friction_estimate.hpp"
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
  Vec3 v_foot_world_mps = Vec3::Zero();  ///< the ground contact point's (the foot's rolling taken out)
  double time_in_contact_s = 0.0;  ///< since the foot's touch-down (0 in swing)
};

class LocomotionController final : public Controller {
 public:
  /// `startup` runs first (it reports telemetry.standing_up while rising) and may be null when
  /// the robot starts standing. tick() is called every tick_period_s (the set-up's
  /// ControllerSetup::tick_period_s). Throws std::invalid_argument on invalid configuration or a
  /// tick period that is not a positive number below the MPC update period.
  LocomotionController(const RobotModel& robot, const ControllerConfig& config, std::unique_ptr<Controller> startup,
                       double tick_period_s);

  void tick(const SensorReadings& sensors, const BodyState* ground_truth, const OperatorCommand& command,
            JointTorques& torques, ControllerTelemetry& telemetry) override;

  const LegState& leg(int i) const { return legs_[i]; }
  /// The MPC's supervision: time budget, fault injection, the last good plan, fault counts.
  MpcSupervisor& mpc_supervisor() { return supervisor_; }
  const MpcSupervisor& mpc_supervisor() const { return supervisor_; }
  /// The ground plane the feet have felt.
  const GroundPlane& ground() const { return ground_; }

 private:
  void begin_locomotion(const BodyState& state);
  void update_leg_models(const SensorReadings& sensors, const BodyState& state);
  void update_contacts(double dt_s);
  GroundFeet ground_feet() const;
  void update_ground_plane(double dt_s);
  void update_friction(double dt_s);  ///< the felt friction from the stance feet (estimate/friction_estimate.hpp)
  void guard(const OperatorCommand& raw);
  BodyMotionCommand motion_command() const;
  void plan_footholds(const BodyState& state);
  void run_mpc(const BodyState& state);
  void leg_torques(const BodyState& state, JointTorques& torques);
  void fill_telemetry(const BodyState& state, ControllerTelemetry& telemetry) const;

  RobotModel robot_;
  ControllerConfig config_;
  double tick_s_;
  std::unique_ptr<Controller> startup_;
  bool locomotion_ = false;
  GaitScheduler scheduler_;
  std::array<std::unique_ptr<ConvexMpc>, kNumGaits> mpcs_{};
  MpcInput mpc_input_;
  MpcSupervisor supervisor_;
  std::array<Vec3, kNumLegs> f_cmd_world_N_{};
  GaitId mpc_gait_ = GaitId::kStand;
  StateEstimator estimator_;        ///< `estimator: kalman` (unused with ground truth)
  std::array<LegState, kNumLegs> legs_{};
  GuardState guard_;                ///< the transition guard's state
  GuardOutput guard_out_;           ///< its shaped command and flags this tick
  double capture_margin_m_ = 0.0;   ///< the push test's margin this tick (stand only)
  CommandFilterState filter_;       ///< the rate-limited command and the x-y target
  GroundPlane ground_;              ///< the felt ground
  FrictionEstimate friction_;       ///< the felt friction: the MPC's mu
  double time_since_mpc_s_ = kNever_s;
  double mpc_solve_us_ = 0.0;
  bool mpc_ran_ = false;
  /// contact.observer_gravity_filter_s > 0: the accelerometer's specific force low-passed (body frame)
  Vec3 specific_force_lp_body_mps2_ = Vec3::Zero();
  bool specific_force_lp_started_ = false;
  bool replan_pending_ = false;  ///< a foot touched down or lifted off since the last update
  BodyState state_;
  static constexpr double kNever_s = 1e9;  ///< time since an update that never ran: one is due
};

}  // namespace cmpc
