#pragma once
// What the viewer's window (viewer.hpp) reads from the keyboard and a gamepad, as plain data in
// GLFW's terms; what the keys and sticks mean is the app's (src/app/teleop.hpp).
#include <array>

namespace cmpc::sim {

/// One key press or auto-repeat: the GLFW key code (GLFW_KEY_*) and modifier bits (GLFW_MOD_*).
struct KeyPress {
  int key = 0;
  int mods = 0;
  bool repeat = false;  ///< the key is held and repeating
};

/// A gamepad in GLFW's standard layout (GLFWgamepadstate): axes in [-1, 1] (stick up is
/// negative), buttons 0/1.
struct GamepadState {
  enum Axis { kLeftX = 0, kLeftY, kRightX, kRightY, kLeftTrigger, kRightTrigger };
  enum Button {
    kA = 0, kB, kX, kY, kLeftBumper, kRightBumper, kBack, kStart, kGuide, kLeftThumb, kRightThumb,
    kDpadUp, kDpadRight, kDpadDown, kDpadLeft
  };
  std::array<float, 6> axes{};
  std::array<unsigned char, 15> buttons{};
};

}  // namespace cmpc::sim
