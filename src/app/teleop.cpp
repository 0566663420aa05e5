#include "app/teleop.hpp"
#include "cmpc/math/units.hpp"

#define GLFW_INCLUDE_NONE  // the key codes only
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cmpc::app {

namespace {
constexpr double kStickHeightRange_m = 0.08;  ///< right stick y full deflection
}  // namespace

double apply_dead_zone(double axis, double dead_zone) {
  const double a = std::clamp(axis, -1.0, 1.0);
  if (std::abs(a) <= dead_zone) return 0.0;
  return std::copysign((std::abs(a) - dead_zone) / (1.0 - dead_zone), a);
}

TeleopLimits envelope_limits(const TeleopLimits& base, const Envelope& envelope, GaitId gait, GaitId stepping_gait) {
  if (!envelope.present() || !envelope.of(gait).listed) return base;
  const GaitEnvelope& heights = envelope.of(gait);
  const GaitEnvelope& speeds = envelope.of(gait == GaitId::kStand ? stepping_gait : gait);
  TeleopLimits l = base;
  if (speeds.listed) {
    l.max_vx_mps = speeds.vx_max_mps;
    l.min_vx_mps = speeds.vx_min_mps;
    l.max_vy_mps = speeds.vy_max_mps;
    l.max_yaw_rate_dps = speeds.yaw_rate_max_dps;
  }
  l.min_height_m = heights.body_height_min_m;
  l.max_height_m = heights.body_height_max_m;
  return l;
}

Teleop::Teleop(const OperatorCommand& initial, const TeleopLimits& limits, const Envelope* envelope, GaitId stepping_gait)
    : cmd_(initial), base_(limits), lim_(limits), envelope_(envelope), stepping_gait_(stepping_gait) {
  update_limits();
}

void Teleop::update_limits() {
  lim_ = envelope_ ? envelope_limits(base_, *envelope_, cmd_.gait, stepping_gait_) : base_;
}

void Teleop::follow(const OperatorCommand& scheduled) {
  if (engaged_) return;
  cmd_ = scheduled;
  update_limits();
}

void Teleop::apply(TeleopAction action, GaitId gait) {
  // only what changes the command takes over from the scenario (help, pause, a push do not)
  engaged_ = engaged_ || action <= TeleopAction::kStand;
  const double yaw_step = lim_.yaw_step_dps * kDegToRad;
  const int g = static_cast<int>(cmd_.gait);
  switch (action) {
    case TeleopAction::kFaster: cmd_.vx_mps += lim_.vx_step_mps; break;
    case TeleopAction::kSlower: cmd_.vx_mps -= lim_.vx_step_mps; break;
    case TeleopAction::kLeft: cmd_.vy_mps += lim_.vy_step_mps; break;
    case TeleopAction::kRight: cmd_.vy_mps -= lim_.vy_step_mps; break;
    case TeleopAction::kTurnLeft: cmd_.yaw_rate_radps += yaw_step; break;
    case TeleopAction::kTurnRight: cmd_.yaw_rate_radps -= yaw_step; break;
    case TeleopAction::kHigher: cmd_.body_height_m += lim_.height_step_m; break;
    case TeleopAction::kLower: cmd_.body_height_m -= lim_.height_step_m; break;
    case TeleopAction::kNextGait: cmd_.gait = static_cast<GaitId>((g + 1) % kNumGaits); break;
    case TeleopAction::kPreviousGait: cmd_.gait = static_cast<GaitId>((g + kNumGaits - 1) % kNumGaits); break;
    case TeleopAction::kSelectGait: cmd_.gait = gait; break;
    case TeleopAction::kStand: cmd_.gait = GaitId::kStand; [[fallthrough]];
    case TeleopAction::kStop:
      cmd_.vx_mps = cmd_.vy_mps = cmd_.yaw_rate_radps = 0.0;
      break;
    case TeleopAction::kPush: requests_.push = true; break;
    case TeleopAction::kPause: paused_ = !paused_; break;
    case TeleopAction::kReset:
      requests_.reset = true;
      paused_ = false;
      break;
    case TeleopAction::kQuit: requests_.quit = true; break;
    case TeleopAction::kToggleHelp: requests_.toggle_help = true; break;
    case TeleopAction::kToggleDecorations: requests_.toggle_decorations = true; break;
  }
  update_limits();
  clamp();
}

void Teleop::apply_gamepad(const GamepadState& pad) {
  using P = GamepadState;
  update_limits();
  const double lx = apply_dead_zone(pad.axes[P::kLeftX], lim_.stick_dead_zone);
  const double ly = apply_dead_zone(pad.axes[P::kLeftY], lim_.stick_dead_zone);
  const double rx = apply_dead_zone(pad.axes[P::kRightX], lim_.stick_dead_zone);
  const double ry = apply_dead_zone(pad.axes[P::kRightY], lim_.stick_dead_zone);
  const bool active = lx != 0.0 || ly != 0.0 || rx != 0.0 || ry != 0.0;
  if (active || sticks_active_) {
    engaged_ = true;
    // stick up (negative y) is forward, stick right (positive x) is to the right / clockwise
    cmd_.vx_mps = -ly * (ly < 0 ? lim_.max_vx_mps : -lim_.min_vx_mps);
    cmd_.vy_mps = -lx * lim_.max_vy_mps;
    cmd_.yaw_rate_radps = -rx * lim_.max_yaw_rate_dps * kDegToRad;
    stick_height_offset_m_ = -ry * kStickHeightRange_m;
  }
  sticks_active_ = active;
  auto pressed = [&](int b) { return pad.buttons[b] && !previous_pad_.buttons[b]; };
  if (pressed(P::kA)) apply(TeleopAction::kSelectGait, GaitId::kTrot);
  if (pressed(P::kB)) apply(TeleopAction::kStand);
  if (pressed(P::kX)) apply(TeleopAction::kPush);
  if (pressed(P::kY) || pressed(P::kRightBumper)) apply(TeleopAction::kNextGait);
  if (pressed(P::kLeftBumper)) apply(TeleopAction::kPreviousGait);
  if (pressed(P::kDpadUp)) apply(TeleopAction::kHigher);
  if (pressed(P::kDpadDown)) apply(TeleopAction::kLower);
  if (pressed(P::kStart)) apply(TeleopAction::kPause);
  if (pressed(P::kBack)) apply(TeleopAction::kReset);
  previous_pad_ = pad;
  clamp();
}

OperatorCommand Teleop::command() const {
  OperatorCommand c = cmd_;
  c.body_height_m = std::clamp(c.body_height_m + stick_height_offset_m_, lim_.min_height_m, lim_.max_height_m);
  return c;
}

TeleopRequests Teleop::take_requests() {
  const TeleopRequests r = requests_;
  requests_ = {};
  return r;
}

void Teleop::clamp() {
  // steps accumulate in floating point: snap to the step grid so that 0.1 * 3 - 0.1 * 3 is 0
  auto snap = [](double v, double step) { return step > 0 ? std::round(v / step) * step : v; };
  if (!sticks_active_) {
    cmd_.vx_mps = snap(cmd_.vx_mps, lim_.vx_step_mps);
    cmd_.vy_mps = snap(cmd_.vy_mps, lim_.vy_step_mps);
    cmd_.yaw_rate_radps = snap(cmd_.yaw_rate_radps, lim_.yaw_step_dps * kDegToRad);
  }
  cmd_.vx_mps = std::clamp(cmd_.vx_mps, lim_.min_vx_mps, lim_.max_vx_mps);
  cmd_.vy_mps = std::clamp(cmd_.vy_mps, -lim_.max_vy_mps, lim_.max_vy_mps);
  const double max_yaw = lim_.max_yaw_rate_dps * kDegToRad;
  cmd_.yaw_rate_radps = std::clamp(cmd_.yaw_rate_radps, -max_yaw, max_yaw);
  cmd_.body_height_m = std::clamp(cmd_.body_height_m, lim_.min_height_m, lim_.max_height_m);
}

// --- the viewer's keys ------------------------------------------------------------------------

const std::vector<KeyBinding>& key_bindings() {
  using A = TeleopAction;
  static const std::vector<KeyBinding> bindings = [] {
    std::vector<KeyBinding> b = {
        {GLFW_KEY_UP, "Up / W", A::kFaster, GaitId::kStand, true, "forward velocity +0.1 m/s"},
        {GLFW_KEY_W, nullptr, A::kFaster, GaitId::kStand, true, nullptr},
        {GLFW_KEY_DOWN, "Down / S", A::kSlower, GaitId::kStand, true, "forward velocity -0.1 m/s"},
        {GLFW_KEY_S, nullptr, A::kSlower, GaitId::kStand, true, nullptr},
        {GLFW_KEY_LEFT, "Left / A", A::kLeft, GaitId::kStand, true, "lateral velocity +0.1 m/s (left)"},
        {GLFW_KEY_A, nullptr, A::kLeft, GaitId::kStand, true, nullptr},
        {GLFW_KEY_RIGHT, "Right / D", A::kRight, GaitId::kStand, true, "lateral velocity -0.1 m/s (right)"},
        {GLFW_KEY_D, nullptr, A::kRight, GaitId::kStand, true, nullptr},
        {GLFW_KEY_Q, "Q / E", A::kTurnLeft, GaitId::kStand, true, "yaw rate +/-15 deg/s (turn left / right)"},
        {GLFW_KEY_E, nullptr, A::kTurnRight, GaitId::kStand, true, nullptr},
        {GLFW_KEY_PAGE_UP, "PgUp / PgDn", A::kHigher, GaitId::kStand, true, "body height +/-2 cm"},
        {GLFW_KEY_PAGE_DOWN, nullptr, A::kLower, GaitId::kStand, true, nullptr},
        {GLFW_KEY_EQUAL, nullptr, A::kHigher, GaitId::kStand, true, nullptr},
        {GLFW_KEY_MINUS, nullptr, A::kLower, GaitId::kStand, true, nullptr},
    };
    for (int g = 0; g < kNumGaits; ++g)
      b.push_back({GLFW_KEY_0 + g, g == 0 ? "0 .. 7" : nullptr, A::kSelectGait, static_cast<GaitId>(g), false,
                   g == 0 ? "gait: 0 stand, 1 trot, 2 flying_trot, 3 pace,\n4 bound, 5 pronk, 6 gallop, 7 three_leg"
                          : nullptr});
    const std::vector<KeyBinding> rest = {
        {GLFW_KEY_G, "G / Shift+G", A::kNextGait, GaitId::kStand, false, "next / previous gait"},
        {GLFW_KEY_X, "X", A::kStand, GaitId::kStand, false, "stand: zero velocity, stand gait"},
        {GLFW_KEY_Z, "Z", A::kStop, GaitId::kStand, false, "zero velocity, keep the gait"},
        {GLFW_KEY_P, "P", A::kPush, GaitId::kStand, false, "push the trunk sideways (300 N, 0.1 s)"},
        {GLFW_KEY_SPACE, "Space", A::kPause, GaitId::kStand, false, "pause / resume"},
        {GLFW_KEY_BACKSPACE, "Backspace / R", A::kReset, GaitId::kStand, false, "reset the robot"},
        {GLFW_KEY_R, nullptr, A::kReset, GaitId::kStand, false, nullptr},
        {GLFW_KEY_F, "F", A::kToggleDecorations, GaitId::kStand, false, "show / hide forces and footholds"},
        {GLFW_KEY_H, "H / F1", A::kToggleHelp, GaitId::kStand, false, "show / hide this help"},
        {GLFW_KEY_F1, nullptr, A::kToggleHelp, GaitId::kStand, false, nullptr},
        {GLFW_KEY_ESCAPE, "Esc", A::kQuit, GaitId::kStand, false, "quit"},
    };
    b.insert(b.end(), rest.begin(), rest.end());
    return b;
  }();
  return bindings;
}

std::optional<KeyBinding> binding_for_key(int key, int mods, bool repeat) {
  for (const KeyBinding& b : key_bindings()) {
    if (b.key != key) continue;
    if (repeat && !b.repeats) return std::nullopt;
    KeyBinding out = b;
    if (b.action == TeleopAction::kNextGait && (mods & GLFW_MOD_SHIFT)) out.action = TeleopAction::kPreviousGait;
    return out;
  }
  return std::nullopt;
}

std::string key_help_text() {
  std::string s;
  char line[256];
  for (const KeyBinding& b : key_bindings()) {
    if (!b.name) continue;
    std::string what = b.what;
    for (std::size_t i = what.find('\n'); i != std::string::npos; i = what.find('\n', i + 1))
      what.replace(i, 1, "\n" + std::string(18, ' '));  // continuation lines line up
    std::snprintf(line, sizeof line, "  %-15s %s\n", b.name, what.c_str());
    s += line;
  }
  s += "  mouse           left drag: rotate, right drag: pan, wheel: zoom\n";
  return s;
}

void key_help_columns(std::string& keys, std::string& what) {
  keys.clear();
  what.clear();
  for (const KeyBinding& b : key_bindings()) {
    if (!b.name) continue;
    keys.append(b.name).append("\n");
    what.append(b.what).append("\n");
    for (const char* c = b.what; *c; ++c)
      if (*c == '\n') keys.append("\n");  // a continuation line of the description
  }
  keys.append("mouse drag\nmouse wheel\n");
  what.append("rotate (left button), pan (right button)\nzoom\n");
}

std::string gamepad_help_text() {
  return "  left stick      forward / lateral velocity (up to 2 m/s forward, 0.8 m/s sideways)\n"
         "  right stick     x: yaw rate (120 deg/s), y: body height +/-8 cm\n"
         "  A / B           trot / stand      X: push      Y, RB / LB: next / previous gait\n"
         "  D-pad up/down   body height       Start: pause      Back: reset\n";
}

}  // namespace cmpc::app
