#include "cmpc/scenario/session.hpp"

#include <cmath>

#include "cmpc/control/controller_factory.hpp"
#include "cmpc/control/model_check.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/sim/simulation.hpp"
#include "cmpc/math/units.hpp"
#include "cmpc/config/robot_file.hpp"

namespace cmpc::scenario {

namespace {


RobotModel true_robot(const Scenario& sc) {
  const RobotModel nominal = load_robot_model(sc.robot_path);
  const RobotOverrides& ro = sc.robot_overrides;
  RobotModel r = nominal;  // an override sets every joint's limit
  if (ro.joint_torque_limit_Nm) r.joint_torque_limit_Nm = Vec3::Constant(*ro.joint_torque_limit_Nm);
  if (ro.joint_velocity_limit_radps) r.joint_velocity_limit_radps = Vec3::Constant(*ro.joint_velocity_limit_radps);
  return r;
}

OperatorCommand initial_command(const RobotModel& robot) {
  OperatorCommand c;
  c.body_height_m = robot.nominal_body_height_m;
  return c;
}

sim::SimulationOptions simulation_options(const Scenario& sc, std::uint64_t seed) {
  sim::SimulationOptions so;
  so.terrain = sc.terrain;
  so.initial_lying = sc.initial_lying;
  so.payload_kg = sc.robot_overrides.payload_kg;
  so.payload_offset_body_m = sc.robot_overrides.payload_offset_body_m;
  so.sensor_noise_scale = sc.robot_overrides.sensor_noise_scale;
  so.seed = seed;
  return so;
}

}  // namespace

std::string_view fall_reason(const BodyState& b, double height_above_terrain, bool trunk_contact, double nominal_height) {
  if (height_above_terrain < kFallHeightFraction * nominal_height) return "trunk too low";
  if (std::abs(b.rpy_rad.x()) * kRadToDeg > kFallAngle_deg) return "roll over 60 deg";
  if (std::abs(b.rpy_rad.y()) * kRadToDeg > kFallAngle_deg) return "pitch over 60 deg";
  if (trunk_contact) return "trunk touched the terrain";
  return "";
}

Session::Session(const Scenario& scenario, const SessionOptions& options)
    : scenario_(scenario),
      options_(options),
      robot_(true_robot(scenario)),
      schedule_(scenario.commands, initial_command(robot_)),
      sim_(std::make_unique<sim::Simulation>(robot_, simulation_options(scenario, scenario.seed))) {
  reset(scenario.seed);  // builds the controller (and the model check): a bad override is reported there
}

Session::~Session() = default;

void Session::reset(std::uint64_t seed) {
  ControllerSetup setup;
  setup.robot = &robot_;
  setup.config_dir = repo_root() + "/config";
  setup.overrides = scenario_.controller_overrides;
  setup.estimator = scenario_.estimator;
  setup.tick_period_s = sim::kTickPeriod_s;
  setup.starts_lying = scenario_.initial_lying;
  try {
    config_ = load_setup_config(setup);
    model_warnings_ = model_mismatch_warnings(robot_, config_);
    controller_ = make_controller(setup, config_);
  } catch (const ControllerConfigError& e) {
    throw YamlError(scenario_.file, "controller_overrides." + e.key(), e.what());
  }
  sim_->reset(seed);
  seed_ = seed;
  status_ = StepStatus::kOk;
  fall_ = FallState{};
  armed_ = !scenario_.initial_lying;
  operator_push_N_.setZero();
  operator_push_until_s_ = -1.0;
  sample_ = TickSample{};
  sample_.command = scheduled_command();
  sample_state();
  sim_->true_state(truth_now_);
}

void Session::sample_state() {
  TickSample& k = sample_;
  k.t_s = sim_->time_s();
  sim_->true_state(k.truth);
  k.q_rad = sim_->true_q_rad();
  k.dq_radps = sim_->true_dq_radps();
  k.foot_contacts = sim_->foot_contacts();
  k.terrain_z_m = sim_->terrain().height(k.truth.p_world_m.x(), k.truth.p_world_m.y());
  k.height_above_terrain_m = k.truth.p_world_m.z() - k.terrain_z_m;
}

StepStatus Session::step(const OperatorCommand& command, int ticks) {
  for (int i = 0; i < ticks && status_ == StepStatus::kOk; ++i) tick(command);
  return status_;
}

StepStatus Session::step_scheduled(int ticks) {
  for (int i = 0; i < ticks && status_ == StepStatus::kOk; ++i) tick(scheduled_command());
  return status_;
}

void Session::push(const Vec3& force_world_N, double duration_s) {
  operator_push_N_ = force_world_N;
  operator_push_until_s_ = time_s() + duration_s;
}

OperatorCommand Session::scheduled_command() const { return schedule_.at(time_s()); }

double Session::time_s() const { return sim_->time_s(); }

const std::vector<std::string>& Session::warnings() const { return sim_->warnings(); }

StepStatus Session::tick(const OperatorCommand& command) {
  TickSample& k = sample_;
  k.command = command;
  sim_->read_sensors(k.sensors);
  sample_state();
  const bool ground_truth = scenario_.estimator == EstimatorChoice::kGroundTruth;
  controller_->tick(k.sensors, ground_truth ? &k.truth : nullptr, command, torques_, k.telemetry);
  k.tau_Nm = sim_->set_torques(torques_.tau_Nm);

  // the operator's push, then every scenario disturbance active at t (the last one's point)
  Vec3 force = k.t_s < operator_push_until_s_ ? operator_push_N_ : Vec3::Zero();
  Vec3 point = Vec3::Zero();
  for (const Disturbance& d : scenario_.disturbances) {
    if (k.t_s < d.t_s || k.t_s >= d.t_s + d.duration_s) continue;
    force += d.force_in_body_frame ? Vec3(k.truth.R_body_to_world * d.force_N) : d.force_N;
    point = d.point_body_m;
  }
  sim_->set_push(force, point);

  armed_ = armed_ || !k.telemetry.standing_up;
  if (armed_ && !fall_.fell) {
    const std::string_view why =
        fall_reason(k.truth, k.height_above_terrain_m, sim_->trunk_touches_terrain(), robot_.nominal_body_height_m);
    if (!why.empty()) fall_ = {true, k.t_s, why};
  }
  if (fall_.fell && k.t_s >= fall_.time_s + options_.stop_after_fall_s) return status_ = StepStatus::kRunOver;
  if (sim_->tick() == sim::TickStatus::kDiverged) return status_ = StepStatus::kDiverged;
  sim_->true_state(truth_now_);
  return status_;
}

}  // namespace cmpc::scenario
