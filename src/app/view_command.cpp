// `cmpc view [SCENARIO.yaml]`: the interactive viewer. Runs the scenario's robot, terrain and
// controller live at real time in a MuJoCo window (src/cmpc/sim/viewer.hpp), driven from the
// keyboard or a gamepad (src/app/teleop.hpp), on a simulation session (src/cmpc/scenario/session.hpp). The scenario's `commands` play until the
// first key or stick input; from then on the operator drives. `--log FILE` writes what happened
// (a CSV at 50 Hz of simulated time), `--duration S` quits by itself.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command_registry.hpp"
#include "app/teleop.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/scenario/session.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/scenario/command_schedule.hpp"
#include "app/teleop.hpp"
#include "cmpc/sim/simulation.hpp"
#include "cmpc/sim/viewer.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc::app {

namespace {

constexpr double kLogPeriod_s = 0.02;            ///< --log rows every 20 ms of simulated time
/// At most this much simulated time per frame (x --speed): one slow frame (llvmpipe compiling the
/// shaders of a new render level) is caught up at the next; frames slower than 4 fps put the
/// simulation behind real time (slow motion). The render governor keeps frames well above that.
constexpr double kMaxSimPerFrame_s = 0.25;
constexpr double kPushForce_N = 300.0, kPushDuration_s = 0.1;

struct ViewArgs {
  std::string scenario;   ///< empty: stand on flat ground
  std::string log;
  double duration_s = 0.0;  ///< 0: until the window closes
  std::string size = "1280x720";
  int msaa = 4;
  double speed = 1.0;     ///< simulated seconds per wall second
  std::string quality = "auto";  ///< auto (the governor) or a fixed level 0..4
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
  void row(const scenario::Session& session, double last_mpc_us, const OperatorCommand& cmd, double wall_s,
           bool paused, bool teleop, const std::string& event) {
    if (!out_.is_open()) return;
    const scenario::TickSample& k = session.last_tick();
    const BodyState& b = k.truth;
    const Vec3 v = rot_z(b.rpy_rad.z()).transpose() * b.v_world_mps;
    std::string contacts;
    for (bool c : k.telemetry.contact_scheduled) contacts += c ? '1' : '0';
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%.3f,%.3f,%s,%s,%.3f,%.3f,%.2f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f,%s,%.1f,%d,%d,%d,%s\n",
                  session.time_s(), wall_s, std::string(gait_name(k.telemetry.gait)).c_str(),
                  std::string(gait_name(cmd.gait)).c_str(), cmd.vx_mps, cmd.vy_mps, cmd.yaw_rate_radps * kRadToDeg,
                  cmd.body_height_m, b.p_world_m.x(), b.p_world_m.y(), b.p_world_m.z(), v.x(), v.y(),
                  b.omega_world_radps.z() * kRadToDeg, b.rpy_rad.x() * kRadToDeg, b.rpy_rad.y() * kRadToDeg,
                  contacts.c_str(), last_mpc_us, paused, teleop, session.fall().fell, event.c_str());
    out_ << buf << std::flush;  // flushed: a test reads it while the viewer runs
  }

 private:
  std::ofstream out_;
};

std::string action_name(const KeyBinding& b) {
  using A = TeleopAction;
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
  int fixed_level = -1;  // -1: the governor chooses
  if (a.quality != "auto") {
    if (a.quality.size() != 1 || a.quality[0] < '0' || a.quality[0] >= '0' + sim::kRenderLevels) {
      std::cerr << "cmpc view: bad input: --quality " << a.quality << ": expected auto or a level 0 to "
                << sim::kRenderLevels - 1 << "\n";
      return kExitBadInput;
    }
    fixed_level = a.quality[0] - '0';
  }
  vo.title = "cmpc view: " + sc.name;
  try {
    ViewLog log(a.log);
    scenario::Session session(sc);
    sim::Simulation& simulation = session.simulation();
    sim::Viewer viewer(vo);
    viewer.attach(simulation.model());
    // the sticks and keys reach the robot's envelope, as the controller clamps to it
    const ControllerConfig& config = session.controller_config();
    const Envelope* envelope = config.transitions.envelope_clamp && config.envelope.present() ? &config.envelope : nullptr;
    const GaitId stepping = config.transitions.stepping_gait;
    Teleop teleop(session.scheduled_command(), TeleopLimits{}, envelope, stepping);
    bool show_help = false;
    std::string help_keys, help_what, labels, values;
    key_help_columns(help_keys, help_what);
    const auto wall_start = std::chrono::steady_clock::now();
    auto wall_now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
    double last_wall = wall_now(), next_log_s = 0.0, last_mpc_us = 0.0;
    double wall_at_reset = last_wall, lag_s = 0.0, last_draw_s = 0.0;
    bool was_reset = false;
    long frames = 0;  // since the start or the last reset
    sim::RenderGovernor::Params gp;
    gp.target_rtf = a.speed;
    if (fixed_level >= 0) {
      gp.start_level = fixed_level;
      gp.adapt = false;
    }
    sim::RenderGovernor governor(gp);
    std::string events;
    auto log_row = [&](double wall_s, const std::string& event) {
      log.row(session, last_mpc_us, teleop.command(), wall_s, teleop.paused(), teleop.engaged(), event);
    };
    std::cout << "cmpc view: " << sc.name << " (H shows the keys, Esc quits)\n" << std::flush;
    while (!viewer.should_close()) {
      for (const sim::KeyPress& key : viewer.poll_keys()) {
        const std::optional<KeyBinding> b = binding_for_key(key.key, key.mods, key.repeat);
        if (!b) continue;
        teleop.apply(b->action, b->gait);
        events += (events.empty() ? "" : " ") + action_name(*b);
      }
      if (auto pad = viewer.gamepad()) teleop.apply_gamepad(*pad);
      const TeleopRequests req = teleop.take_requests();
      if (req.quit) {
        log_row(wall_now(), events);
        break;
      }
      if (req.toggle_help) show_help = !show_help;
      if (req.toggle_decorations) viewer.draw_options().forces = viewer.draw_options().footholds =
                                      !viewer.draw_options().forces;
      if (req.reset) {
        session.reset(sc.seed);
        teleop = Teleop(session.scheduled_command(), TeleopLimits{}, envelope, stepping);
        next_log_s = 0.0;
        last_mpc_us = 0.0;
        wall_at_reset = wall_now();  // the exit line counts from here
        was_reset = true;
        frames = 0;
        lag_s = 0.0;
      }
      if (req.push) session.push(session.last_tick().truth.R_body_to_world * Vec3(0.0, kPushForce_N, 0.0), kPushDuration_s);
      // advance the simulation by the wall time since the last frame (capped: slow motion); the
      // fraction of a tick left over is carried to the next frame
      const double now = wall_now();
      const double frame_wall_s = now - last_wall;
      last_wall = now;
      const double sim_before_s = session.time_s();
      const bool diverged = session.status() == scenario::StepStatus::kDiverged;
      const bool running = !teleop.paused() && !diverged && session.status() == scenario::StepStatus::kOk;
      if (running) {
        lag_s = std::min(lag_s + frame_wall_s * a.speed, kMaxSimPerFrame_s * a.speed);
        const long ticks = static_cast<long>(std::floor(lag_s / sim::kTickPeriod_s + 1e-9));
        lag_s -= static_cast<double>(ticks) * sim::kTickPeriod_s;
        for (long i = 0; i < ticks; ++i) {
          teleop.follow(session.scheduled_command());
          const scenario::StepStatus status = session.step(teleop.command());
          if (session.last_tick().telemetry.mpc_solved_this_tick) last_mpc_us = session.last_tick().telemetry.mpc_solve_us;
          if (status != scenario::StepStatus::kOk) break;
          const bool due = session.time_s() >= next_log_s - 1e-9;
          if (due || !events.empty()) {
            log_row(now, events);
            events.clear();
            if (due) next_log_s += kLogPeriod_s;
          }
        }
      } else {
        lag_s = 0.0;
        if (!events.empty()) {
          log_row(now, events);
          events.clear();
        }
      }
      // the previous frame's drawing is part of this frame's wall time
      if (!req.reset) governor.frame(frame_wall_s, session.time_s() - sim_before_s, last_draw_s, running);
      const int level = governor.level();
      const scenario::TickSample& k = session.last_tick();
      sim::OverlayInputs in;
      in.t_s = session.time_s();
      in.height_above_terrain_m = k.height_above_terrain_m;
      in.last_mpc_solve_us = last_mpc_us;
      in.realtime_factor = governor.realtime_factor();
      sim::status_overlay(in, teleop.command(), k.truth, k.telemetry, labels, values);
      std::string bottom = teleop.paused() ? "PAUSED (Space resumes)" : "";
      if (session.status() == scenario::StepStatus::kDiverged) bottom = "the simulation diverged: Backspace resets";
      else if (session.fall().fell) bottom = "fallen (" + std::string(session.fall().reason) + "): Backspace resets";
      if (!teleop.engaged()) bottom += std::string(bottom.empty() ? "" : "   ") + "playing the scenario's commands";
      if (level > 0)
        bottom += std::string(bottom.empty() ? "" : "   ") + "render: " + sim::render_quality_name(level) +
                  (fixed_level >= 0 ? "" : " (auto)");
      if (!show_help) bottom += std::string(bottom.empty() ? "" : "   ") + "H: keys";
      const double draw_start = wall_now();
      viewer.draw(simulation.model(), simulation.data(), &k.telemetry, labels, values, show_help ? help_keys : "",
                  help_what, bottom, level);
      last_draw_s = wall_now() - draw_start;
      ++frames;
      if (a.duration_s > 0 && session.time_s() >= a.duration_s) break;
      viewer.pace();
    }
    log_row(wall_now(), "end");
    const double wall_s = wall_now() - wall_at_reset;  // since the start or the last reset
    std::cout << std::fixed << std::setprecision(2) << "cmpc view: " << session.time_s() << " s simulated in "
              << wall_s << " s (" << (wall_s > 0 ? session.time_s() / wall_s : 0.0) << "x real time, "
              << std::setprecision(1) << (wall_s > 0 ? frames / wall_s : 0.0) << " fps"
              << (was_reset ? ", since the last reset" : "") << "); wall time per render level:";
    const auto& at = governor.time_at_level_s();
    for (int i = 0; i < sim::kRenderLevels; ++i)
      if (at[i] > 0) std::cout << " " << sim::render_quality_name(i) << " " << std::setprecision(1) << at[i] << " s";
    std::cout << "\n";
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
      ->check(kNonNegative);
  v->add_option("--size", a->size, "window size WxH (default 1280x720)");
  v->add_option("--msaa", a->msaa, "multisampling samples at full quality (default 4; 0 is faster on a software "
                                   "renderer)")
      ->check(CLI::Range(0, 16));
  v->add_option("--quality", a->quality, "render quality: auto (default: starts at 3, lowered when the viewer "
                                         "falls behind real time, raised when it has room) or a fixed level: 0 full, "
                                         "1 no MSAA, 2 no shadows, 3 70% resolution, 4 50%, 5 35%");
  v->add_option("--speed", a->speed, "simulated seconds per wall-clock second (default 1: real time)")
      ->check(CLI::Range(0.05, 10.0));
  v->footer("Keys:\n" + key_help_text() + "Gamepad (GLFW's standard mapping, first connected):\n" +
            gamepad_help_text() +
            "The scenario's commands play until a key or stick changes the command; then the operator drives.\n"
            "Needs a display (for a virtual one: Xvfb :99 & DISPLAY=:99 cmpc view).\n"
            "Exit status: 0 closed normally, 1 no window or a failure, 2 bad input.");
  v->callback([a, exit_code] { *exit_code = view(*a); });
}

}  // namespace

static const bool kRegistered = register_command(&add_view_command);

}  // namespace cmpc::app
