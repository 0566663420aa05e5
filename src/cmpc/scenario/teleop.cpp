#include "cmpc/scenario/teleop.hpp"

#include <algorithm>
#include <cmath>

namespace cmpc::scenario {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kStickHeightRange_m = 0.08;  ///< right stick y full deflection
}  // namespace

double apply_dead_zone(double axis, double dead_zone) {
  const double a = std::clamp(axis, -1.0, 1.0);
  if (std::abs(a) <= dead_zone) return 0.0;
  return std::copysign((std::abs(a) - dead_zone) / (1.0 - dead_zone), a);
}

Teleop::Teleop(const OperatorCommand& initial, const TeleopLimits& limits) : cmd_(initial), lim_(limits) {}

void Teleop::follow(const OperatorCommand& scheduled) {
  if (!engaged_) cmd_ = scheduled;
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
  clamp();
}

void Teleop::apply_gamepad(const GamepadState& pad) {
  using P = GamepadState;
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

}  // namespace cmpc::scenario
