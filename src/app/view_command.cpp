// `cmpc view [SCENARIO.yaml]`: the interactive viewer. Runs the scenario's robot, terrain and
// controller live at real time in a MuJoCo window (src/cmpc/sim/viewer.hpp), driven from the
// keyboard or a gamepad (src/cmpc/scenario/teleop.hpp). The scenario's `commands` play until the
// first key or stick input; from then on the operator drives. `--log FILE` writes what happened
// (a CSV at 50 Hz of simulated time), `--duration S` quits by itself.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command_registry.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/scenario/teleop.hpp"
#include "cmpc/sim/simulation.hpp"
#include "cmpc/sim/viewer.hpp"

namespace cmpc::app {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kLogPeriod_s = 0.02;            ///< --log rows every 20 ms of simulated time
constexpr double kMaxSimPerFrame_s = 0.05;        ///< slower machines run in slow motion
constexpr double kPushForce_N = 300.0, kPushDuration_s = 0.1;

struct ViewArgs {
  std::string scenario;   ///< empty: stand on flat ground
  std::string log;
  double duration_s = 0.0;  ///< 0: until the window closes
  std::string size = "1280x720";
  int msaa = 4;
  double speed = 1.0;     ///< simulated seconds per wall second
};

/// The scenario used without a file: stand up on flat ground, then wait for the operator.
scenario::Scenario default_scenario() {
  scenario::Scenario sc;
  sc.name = "view";
  sc.description = "flat ground, stand up and wait for the operator";
  sc.robot = "cheetah3";
  sc.robot_path = scenario::repo_root() + "/robots/cheetah3.yaml";
  sc.estimator = EstimatorChoice::kGroundTruth;
  sc.initial_lying = true;
  scenario::CommandEntry stand;
  stand.gait = GaitId::kStand;
  sc.commands.push_back(stand);
  return sc;
}

/// One live run: the simulated robot, its controller and the scenario's command schedule (built
/// as the scenario runner builds them).
struct LiveRun {
  RobotModel robot;
  std::unique_ptr<sim::Simulation> sim;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<scenario::CommandSchedule> schedule;
  SensorReadings sensors;
  BodyState truth;
  JointTorques torques;
  ControllerTelemetry telemetry;
  double push_until_s = -1.0;
  Vec3 push_world_N = Vec3::Zero();
  double last_mpc_us = 0.0;
};

std::unique_ptr<LiveRun> make_live_run(const scenario::Scenario& sc) {
  auto run = std::make_unique<LiveRun>();
  const RobotModel nominal = load_robot_model(sc.robot_path);
  const scenario::RobotOverrides& ro = sc.robot_overrides;
  run->robot = sim::with_actuator_limits(nominal, ro.torque_limit_Nm.value_or(nominal.joint_torque_limit_Nm),
                                         ro.joint_velocity_limit_radps.value_or(nominal.joint_velocity_limit_radps));
  sim::SimulationOptions so;
  so.terrain = sc.terrain;
  so.initial_lying = sc.initial_lying;
  so.payload_kg = ro.payload_kg;
  so.payload_offset_body_m = ro.payload_offset_body_m;
  so.sensor_noise_scale = ro.sensor_noise_scale;
  so.seed = sc.seed;
  run->sim = std::make_unique<sim::Simulation>(run->robot, so);
  ControllerSetup setup;
  setup.robot = &run->robot;
  setup.config_dir = scenario::repo_root() + "/config";
  setup.overrides = sc.controller_overrides;
  setup.estimator = sc.estimator;
  setup.tick_period_s = sim::kTickPeriod_s;
  setup.starts_lying = sc.initial_lying;
  try {
    run->controller = make_controller(setup);
  } catch (const ControllerConfigError& e) {
    throw YamlError(sc.file, "controller_overrides." + e.key(), e.what());
  }
  OperatorCommand initial;
  initial.body_height_m = run->robot.nominal_body_height_m;
  run->schedule = std::make_unique<scenario::CommandSchedule>(sc.commands, initial);
  run->sim->true_state(run->truth);
  return run;
}

/// One controller tick and one simulation step with `command`; false when the simulation diverged.
bool step(const scenario::Scenario& sc, LiveRun& run, const OperatorCommand& command) {
  const double t = run.sim->time_s();
  run.sim->read_sensors(run.sensors);
  run.sim->true_state(run.truth);
  run.controller->tick(run.sensors, sc.estimator == EstimatorChoice::kGroundTruth ? &run.truth : nullptr, command,
                       run.torques, run.telemetry);
  if (run.telemetry.mpc_solved_this_tick) run.last_mpc_us = run.telemetry.mpc_solve_us;
  run.sim->set_torques(run.torques.tau_Nm);
  Vec3 force = t < run.push_until_s ? run.push_world_N : Vec3::Zero();
  Vec3 point = Vec3::Zero();
  for (const scenario::Disturbance& d : sc.disturbances)
    if (t >= d.t_s && t < d.t_s + d.duration_s) {
      force += d.force_in_body_frame ? Vec3(run.truth.R_body_to_world * d.force_N) : d.force_N;
      point = d.point_body_m;
    }
  run.sim->set_push(force, point);
  return run.sim->tick() == sim::TickStatus::kOk;
}

/// The fall condition of DESIGN.md, for the overlay and the log.
bool fallen(const LiveRun& run) {
  const BodyState& b = run.truth;
  const double height = b.p_world_m.z() - run.sim->terrain().height(b.p_world_m.x(), b.p_world_m.y());
  return !run.telemetry.standing_up &&
         (height < 0.4 * run.robot.nominal_body_height_m || std::abs(b.rpy_rad.x()) * kRadToDeg > 60 ||
          std::abs(b.rpy_rad.y()) * kRadToDeg > 60);
}

/// The --log file: one row every 20 ms of simulated time and one per event.
class ViewLog {
 public:
  explicit ViewLog(const std::string& path) {
    if (path.empty()) return;
    out_.open(path);
    if (!out_) throw std::runtime_error("cannot write " + path);
    out_ << "t_s,wall_s,gait,cmd_gait,cmd_vx_mps,cmd_vy_mps,cmd_yaw_rate_dps,cmd_body_height_m,x_m,y_m,z_m,"
            "vx_mps,vy_mps,yaw_rate_dps,roll_deg,pitch_deg,contacts,mpc_solve_us,paused,teleop,fallen,event\n";
  }
  void row(const LiveRun& run, const OperatorCommand& cmd, double wall_s, bool paused, bool teleop,
           const std::string& event) {
    if (!out_.is_open()) return;
    const BodyState& b = run.truth;
    const Vec3 v = rot_z(b.rpy_rad.z()).transpose() * b.v_world_mps;
    std::string contacts;
    for (bool c : run.telemetry.contact_scheduled) contacts += c ? '1' : '0';
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%.3f,%.3f,%s,%s,%.3f,%.3f,%.2f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f,%s,%.1f,%d,%d,%d,%s\n",
                  run.sim->time_s(), wall_s, std::string(gait_name(run.telemetry.gait)).c_str(),
                  std::string(gait_name(cmd.gait)).c_str(), cmd.vx_mps, cmd.vy_mps, cmd.yaw_rate_radps * kRadToDeg,
                  cmd.body_height_m, b.p_world_m.x(), b.p_world_m.y(), b.p_world_m.z(), v.x(), v.y(),
                  b.omega_world_radps.z() * kRadToDeg, b.rpy_rad.x() * kRadToDeg, b.rpy_rad.y() * kRadToDeg,
                  contacts.c_str(), run.last_mpc_us, paused, teleop, fallen(run), event.c_str());
    out_ << buf << std::flush;  // flushed: a test reads it while the viewer runs
  }

 private:
  std::ofstream out_;
};

std::string action_name(const sim::KeyBinding& b) {
  using A = scenario::TeleopAction;
  switch (b.action) {
    case A::kSelectGait: return "gait:" + std::string(gait_name(b.gait));
    case A::kFaster: return "faster";
    case A::kSlower: return "slower";
    case A::kLeft: return "left";
    case A::kRight: return "right";
    case A::kTurnLeft: return "turn_left";
    case A::kTurnRight: return "turn_right";
    case A::kHigher: return "higher";
    case A::kLower: return "lower";
    case A::kNextGait: return "next_gait";
    case A::kPreviousGait: return "previous_gait";
    case A::kStop: return "stop";
    case A::kStand: return "stand";
    case A::kPush: return "push";
    case A::kPause: return "pause";
    case A::kReset: return "reset";
    case A::kQuit: return "quit";
    case A::kToggleHelp: return "help";
    case A::kToggleDecorations: return "decorations";
  }
  return "?";
}

int view(const ViewArgs& a) {
  scenario::Scenario sc;
  try {
    sc = a.scenario.empty() ? default_scenario() : scenario::load_scenario(a.scenario);
  } catch (const YamlError& e) {
    std::cerr << "cmpc view: bad input: " << e.what() << "\n";
    return kExitBadInput;
  }
  sim::ViewerOptions vo;
  char x = 0;
  std::istringstream size(a.size);
  if (!(size >> vo.width >> x >> vo.height) || x != 'x' || vo.width < 64 || vo.height < 64) {
    std::cerr << "cmpc view: bad input: --size " << a.size << ": expected WxH (e.g. 1280x720)\n";
    return kExitBadInput;
  }
  vo.msaa_samples = a.msaa;
  vo.title = "cmpc view: " + sc.name;
  try {
    ViewLog log(a.log);
    auto run = make_live_run(sc);
    sim::Viewer viewer(vo);
    viewer.attach(run->sim->model());
    scenario::Teleop teleop(run->schedule->at(0.0));
    bool show_help = false;
    std::string help_keys, help_what, labels, values;
    sim::key_help_columns(help_keys, help_what);
    const auto wall_start = std::chrono::steady_clock::now();
    auto wall_now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
    double last_wall = wall_now(), next_log_s = 0.0;
    bool diverged = false;
    std::string events;
    std::cout << "cmpc view: " << sc.name << " (H shows the keys, Esc quits)\n" << std::flush;
    while (!viewer.should_close()) {
      for (const sim::KeyBinding& b : viewer.poll_keys()) {
        teleop.apply(b.action, b.gait);
        events += (events.empty() ? "" : " ") + action_name(b);
      }
      if (auto pad = viewer.gamepad()) teleop.apply_gamepad(*pad);
      const scenario::TeleopRequests req = teleop.take_requests();
      if (req.quit) {
        log.row(*run, teleop.command(), wall_now(), teleop.paused(), teleop.engaged(), events);
        break;
      }
      if (req.toggle_help) show_help = !show_help;
      if (req.toggle_decorations) viewer.draw_options().forces = viewer.draw_options().footholds =
                                      !viewer.draw_options().forces;
      if (req.reset) {
        run = make_live_run(sc);
        viewer.attach(run->sim->model());
        teleop = scenario::Teleop(run->schedule->at(0.0));
        next_log_s = 0.0;
        diverged = false;
      }
      if (req.push) {
        run->push_world_N = run->truth.R_body_to_world * Vec3(0.0, kPushForce_N, 0.0);
        run->push_until_s = run->sim->time_s() + kPushDuration_s;
      }
      // advance the simulation by the wall time since the last frame (capped: slow motion)
      const double now = wall_now();
      const double sim_budget = std::min(kMaxSimPerFrame_s, (now - last_wall) * a.speed);
      last_wall = now;
      if (!teleop.paused() && !diverged) {
        const long ticks = std::lround(sim_budget / sim::kTickPeriod_s);
        for (long i = 0; i < ticks; ++i) {
          teleop.follow(run->schedule->at(run->sim->time_s()));
          if (!step(sc, *run, teleop.command())) {
            diverged = true;
            break;
          }
          const bool due = run->sim->time_s() >= next_log_s - 1e-9;
          if (due || !events.empty()) {
            log.row(*run, teleop.command(), now, teleop.paused(), teleop.engaged(), events);
            events.clear();
            if (due) next_log_s += kLogPeriod_s;
          }
        }
      } else if (!events.empty()) {
        log.row(*run, teleop.command(), now, teleop.paused(), teleop.engaged(), events);
        events.clear();
      }
      sim::status_overlay(run->sim->time_s(), teleop.command(), run->truth, run->telemetry, run->last_mpc_us, labels,
                          values);
      std::string bottom = teleop.paused() ? "PAUSED (Space resumes)" : "";
      if (diverged) bottom = "the simulation diverged: Backspace resets";
      else if (fallen(*run)) bottom = "fallen: Backspace resets";
      if (!teleop.engaged()) bottom += std::string(bottom.empty() ? "" : "   ") + "playing the scenario's commands";
      if (!show_help) bottom += std::string(bottom.empty() ? "" : "   ") + "H: keys";
      viewer.draw(run->sim->model(), run->sim->data(), &run->telemetry, labels, values, show_help ? help_keys : "",
                  help_what, bottom);
      if (a.duration_s > 0 && run->sim->time_s() >= a.duration_s) break;
      viewer.pace();
    }
    log.row(*run, teleop.command(), wall_now(), teleop.paused(), teleop.engaged(), "end");
    std::cout << "cmpc view: " << run->sim->time_s() << " s simulated in " << wall_now() << " s\n";
    return kExitOk;
  } catch (const YamlError& e) {
    std::cerr << "cmpc view: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "cmpc view: " << e.what() << "\n";
    return kExitFailed;
  }
}

void add_view_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* v = app.add_subcommand("view", "Interactive viewer: drive the robot live with the keyboard or a gamepad");
  v->add_option("scenario", a->scenario, "scenario file: robot, terrain, controller, initial commands "
                                         "(default: flat ground, standing)");
  v->add_option("--log", a->log, "write what happened to FILE (CSV, 50 Hz of simulated time, key events)");
  v->add_option("--duration", a->duration_s, "quit after S seconds of simulated time (default: never)")
      ->check(CLI::NonNegativeNumber);
  v->add_option("--size", a->size, "window size WxH (default 1280x720)");
  v->add_option("--msaa", a->msaa, "multisampling samples (default 4; 0 is faster on a software renderer)")
      ->check(CLI::Range(0, 16));
  v->add_option("--speed", a->speed, "simulated seconds per wall-clock second (default 1: real time)")
      ->check(CLI::Range(0.05, 10.0));
  v->footer("Keys:\n" + sim::key_help_text() + "Gamepad (GLFW's standard mapping, first connected):\n" +
            sim::gamepad_help_text() +
            "The scenario's commands play until a key or stick changes the command; then the operator drives.\n"
            "Needs a display (for a virtual one: Xvfb :99 & DISPLAY=:99 cmpc view).\n"
            "Exit status: 0 closed normally, 1 no window or a failure, 2 bad input.");
  v->callback([a, exit_code] { *exit_code = view(*a); });
}

}  // namespace

static const bool kRegistered = register_command(&add_view_command);

}  // namespace cmpc::app
