#pragma once
// Teleoperation: the operator's command from key presses and a gamepad, as the paper's operator
// drove Cheetah 3 with a game controller, and the key bindings of `cmpc view`. Pure logic (no
// window, no GL: the window, src/cmpc/sim/viewer.hpp, hands over key codes and the gamepad state).
//
// Until the first input the viewer plays the scenario's `commands`; from the first input on, the
// command is the operator's (engaged()).
#include <optional>
#include <string>
#include <vector>

#include "cmpc/control/envelope.hpp"
#include "cmpc/control/io.hpp"
#include "cmpc/sim/input.hpp"

namespace cmpc::app {

using sim::GamepadState;

/// What a key or button asks for. The actions up to kStand change the command.
enum class TeleopAction {
  kFaster, kSlower,          ///< forward velocity +/- one step
  kLeft, kRight,             ///< lateral velocity (left positive)
  kTurnLeft, kTurnRight,     ///< yaw rate (counter-clockwise positive)
  kHigher, kLower,           ///< body height
  kNextGait, kPreviousGait,
  kSelectGait,               ///< the gait given with the action
  kStop,                     ///< zero velocities, keep the gait
  kStand,                    ///< zero velocities and the stand gait
  kPush,                     ///< a sideways push on the trunk
  kPause, kReset, kQuit, kToggleHelp, kToggleDecorations,
};

struct TeleopLimits {
  double vx_step_mps = 0.1, vy_step_mps = 0.1, yaw_step_dps = 15.0, height_step_m = 0.02;
  double max_vx_mps = 2.0, min_vx_mps = -1.0, max_vy_mps = 0.8, max_yaw_rate_dps = 120.0;
  double min_height_m = 0.30, max_height_m = 0.55;
  double stick_dead_zone = 0.12;   ///< |axis| below this reads as centred
};

/// The limits for `gait` inside the robot's envelope (control/envelope.hpp): the sticks' full
/// deflection and the keys' clamp become the gait's measured axis limits, the heights its range.
/// A `stand` command's velocities are the stepping gait's (the transition guard steps with them),
/// its heights stand's. Without an envelope, or for a gait it does not list (the guard refuses
/// it), `base`. The steps and the dead zone are always base's.
TeleopLimits envelope_limits(const TeleopLimits& base, const Envelope& envelope, GaitId gait, GaitId stepping_gait);

/// Requests that are not part of the command; each is read (and cleared) once.
struct TeleopRequests {
  bool push = false, reset = false, quit = false, toggle_help = false, toggle_decorations = false;
};

class Teleop {
 public:
  /// With an envelope (kept by pointer: it must outlive the Teleop) the limits follow the
  /// commanded gait's (envelope_limits); nullptr: `limits` throughout.
  explicit Teleop(const OperatorCommand& initial, const TeleopLimits& limits = {}, const Envelope* envelope = nullptr,
                  GaitId stepping_gait = GaitId::kTrot);
  /// The limits in force for the commanded gait.
  const TeleopLimits& limits() const { return lim_; }

  /// Applies one key or button action (kSelectGait takes `gait`). Actions that change the
  /// command engage teleoperation.
  void apply(TeleopAction action, GaitId gait = GaitId::kStand);
  /// The usual two-stick mapping: left stick forward/lateral velocity, right stick x yaw rate,
  /// right stick y body height around the current height; buttons (edge-triggered): A trot,
  /// B stand, X push, Y next gait, bumpers previous/next gait, D-pad up/down height, Start pause,
  /// Back reset. Sticks override the velocities while out of the dead zone (and once more when
  /// they return, which zeroes them).
  void apply_gamepad(const GamepadState& pad);

  /// Follows the scenario's command until the operator engages.
  void follow(const OperatorCommand& scheduled);

  /// The command to send (with the gamepad's height offset applied).
  OperatorCommand command() const;
  bool engaged() const { return engaged_; }
  bool paused() const { return paused_; }
  /// The pending requests, cleared.
  TeleopRequests take_requests();

 private:
  void clamp();
  void update_limits();
  OperatorCommand cmd_;
  TeleopLimits base_, lim_;
  const Envelope* envelope_ = nullptr;
  GaitId stepping_gait_ = GaitId::kTrot;
  TeleopRequests requests_;
  bool engaged_ = false, paused_ = false, sticks_active_ = false;
  double stick_height_offset_m_ = 0.0;
  GamepadState previous_pad_{};
};

/// The axis value with the dead zone removed and the rest rescaled to [-1, 1].
double apply_dead_zone(double axis, double dead_zone);

/// One key binding: the GLFW key, its name in the help, the action (and gait for kSelectGait),
/// whether holding the key repeats it.
struct KeyBinding {
  int key;
  const char* name;
  TeleopAction action;
  GaitId gait;
  bool repeats;
  const char* what;
};

/// Every key binding of the viewer.
const std::vector<KeyBinding>& key_bindings();
/// The bindings for a key press (shift held selects kPreviousGait for G); nullopt when unbound.
std::optional<KeyBinding> binding_for_key(int glfw_key, int mods, bool repeat);
/// The key help as text lines ("Up / W    forward velocity +0.1 m/s"), for --help and the overlay.
std::string key_help_text();
/// The key help as two columns (keys, what they do), for the overlay.
void key_help_columns(std::string& keys, std::string& what);
/// The gamepad mapping as text, for --help.
std::string gamepad_help_text();

}  // namespace cmpc::app
