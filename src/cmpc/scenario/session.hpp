#pragma once
// One simulation session: the simulated robot, its terrain and its controller, built once from a
// Scenario, stepped tick by tick. `cmpc run` (runner.hpp), `cmpc sweep` (sweep.hpp), `cmpc view`
// and `cmpc run --video` all drive one; it is also the surface a Python module wraps, so it is
// kept small: plain accessors returning const references to plain state structs.
//
// What one tick does (step): read the sensors and the true state at t, run the controller
// (make_controller, with the scenario's estimator choice), apply its torques through the motor
// model, apply the pushes active at t (the scenario's disturbances and any operator push), test
// for a fall on the state at t, then advance the physics by one controller period (1 ms) to t + dt.
//
// Frames and units: world frame z up (gravity -z), origin at the start point on the terrain's
// x-y plane; the trunk's body frame x forward, y left, z up, origin at the trunk COM (robot_model.hpp);
// SI units as the field names say (_m, _mps, _rad, _radps, _N, _Nm, _s).
//
// The fall test (docs/scenarios.md, "Falls"): the trunk COM lower than kFallHeightFraction x the nominal body height
// above the terrain under it, |roll| or |pitch| over kFallAngle_deg, or the trunk touching the
// terrain. It is armed once the start-up controller has finished (telemetry.standing_up false)
// for `initial: lying`, from the start for `initial: standing`; the first fall is kept.
//
// The tick does not allocate, throw or do I/O (tests/control/controller_realtime_test.cpp counts);
// construction and reset do all three.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/control/io.hpp"
#include "cmpc/robot/robot_model.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::sim {
class Simulation;
}

namespace cmpc::scenario {

inline constexpr double kFallHeightFraction = 0.4;  ///< of the nominal body height, above the terrain
inline constexpr double kFallAngle_deg = 60.0;      ///< |roll| or |pitch| beyond this is a fall

/// Why the robot counts as fallen, or "" when it has not (the fall test above). The reasons are
/// string literals (no allocation).
std::string_view fall_reason(const BodyState& truth, double height_above_terrain_m, bool trunk_contact,
                             double nominal_height_m);

/// The outcome of a step.
enum class StepStatus {
  kOk,        ///< the physics advanced
  kRunOver,   ///< the last tick was controlled but not advanced: the fall is stop_after_fall_s old
  kDiverged,  ///< the physics diverged during the advance (MuJoCo's state is not to be trusted)
};

struct SessionOptions {
  /// How long the physics runs on after a fall before the session stops advancing (kRunOver);
  /// infinity: it never stops (the viewer). The scenario runner uses 0.5 s.
  double stop_after_fall_s = std::numeric_limits<double>::infinity();
};

/// What one tick saw and did: every input of one log.csv row, at the tick's start time t_s.
struct TickSample {
  double t_s = 0.0;                            ///< simulated time at the start of the tick
  OperatorCommand command;                     ///< the command the controller was given
  SensorReadings sensors;                      ///< what the controller read (with noise and biases)
  BodyState truth;                             ///< the true trunk state at t_s (world frame)
  ControllerTelemetry telemetry;               ///< what the controller made of it (its estimate included)
  Vec12 q_rad = Vec12::Zero();                 ///< true joint angles at t_s, joint_index order
  Vec12 dq_radps = Vec12::Zero();              ///< true joint speeds at t_s
  Vec12 tau_Nm = Vec12::Zero();                ///< applied torques (after the motor model), held to t_s + dt
  std::array<bool, kNumLegs> foot_contacts{};  ///< true foot contacts at t_s (legs 0 FR, 1 FL, 2 HR, 3 HL)
  double terrain_z_m = 0.0;                    ///< terrain height (world z) under the trunk COM at t_s
  double height_above_terrain_m = 0.0;         ///< truth.p_world_m.z() - terrain_z_m
};

/// The first fall of the run, if any.
struct FallState {
  bool fell = false;
  double time_s = 0.0;       ///< t_s of the tick that detected it
  std::string_view reason;   ///< fall_reason's text ("" when not fallen)
};

class Session {
 public:
  /// Builds the robot (robot file with the scenario's robot_overrides), the MuJoCo world
  /// (terrain, payload, sensor noise), the controller and the command schedule, then
  /// reset(scenario.seed). Throws YamlError (a bad controller override, named in the scenario
  /// file), sim::MujocoError, std::runtime_error (unreadable files).
  explicit Session(const Scenario& scenario, const SessionOptions& options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Back to the initial state with `seed` for the sensor noise: the same run, bit for bit, as a
  /// fresh session with that seed. Re-creates the controller (allocates).
  void reset(std::uint64_t seed);

  /// Up to `ticks` ticks with `command`; stops at the first that is not kOk. Once kRunOver or
  /// kDiverged, every further step returns it without doing anything, until reset.
  StepStatus step(const OperatorCommand& command, int ticks = 1);
  /// As step, each tick with the scenario's own command at its time (scheduled_command()).
  StepStatus step_scheduled(int ticks = 1);

  /// An operator push: force_world_N on the trunk COM from now for duration_s, on top of the
  /// scenario's disturbances (which stay as they are). Replaces an earlier operator push.
  void push(const Vec3& force_world_N, double duration_s);

  /// The scenario's command at time_s() (its `commands` list).
  OperatorCommand scheduled_command() const;

  /// Simulated time of the physics state (after the last advance), s.
  double time_s() const;
  std::uint64_t seed() const { return seed_; }
  StepStatus status() const { return status_; }
  /// What the last tick saw and did; after reset, the initial state (t 0, no telemetry yet).
  const TickSample& last_tick() const { return sample_; }
  /// The true trunk state now (at time_s()); after a divergence, the one read before it.
  const BodyState& true_state() const { return truth_now_; }
  const FallState& fall() const { return fall_; }
  /// True once the fall test counts (see above).
  bool fall_test_armed() const { return armed_; }

  const Scenario& scenario() const { return scenario_; }
  /// The true robot (robot_overrides applied); the controller knows the same one (no payload).
  const RobotModel& robot() const { return robot_; }
  /// The controller's configuration (config/controller.yaml, the robot's settings, the scenario's
  /// overrides): the envelope the viewer's teleop clamps to, among others.
  const ControllerConfig& controller_config() const { return config_; }
  /// MuJoCo's warnings of this run (at most 20).
  const std::vector<std::string>& warnings() const;
  /// The controller's model against the robot (control/model_check.hpp), found at construction.
  const std::vector<std::string>& model_warnings() const { return model_warnings_; }
  /// The simulation itself, for the renderers (the viewer, the video) that draw its MuJoCo data.
  sim::Simulation& simulation() { return *sim_; }

 private:
  StepStatus tick(const OperatorCommand& command);
  void sample_state();

  Scenario scenario_;
  SessionOptions options_;
  RobotModel robot_;
  CommandSchedule schedule_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<Controller> controller_;
  ControllerConfig config_;
  std::uint64_t seed_ = 0;
  StepStatus status_ = StepStatus::kOk;
  TickSample sample_;
  BodyState truth_now_;
  JointTorques torques_;
  FallState fall_;
  bool armed_ = false;
  Vec3 operator_push_N_ = Vec3::Zero();
  double operator_push_until_s_ = -1.0;
  std::vector<std::string> model_warnings_;
};

}  // namespace cmpc::scenario
