#pragma once
// The interactive viewer's window (`cmpc view`): a GLFW window with MuJoCo's renderer, a camera
// that follows the trunk (mouse: left drag rotates, right drag pans, wheel zooms), the controller's
// plan drawn into the scene (render.hpp), a status overlay and a help panel. Key presses and the
// first connected gamepad are read here and handed on as GLFW codes (input.hpp); what they mean
// is the app's (src/app/teleop.hpp). This file knows GLFW, the teleoperation logic does not.
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "cmpc/control/io.hpp"
#include "cmpc/sim/input.hpp"
#include "cmpc/sim/render.hpp"

struct GLFWwindow;

namespace cmpc::sim {

struct ViewerOptions {
  int width = 1280, height = 720;
  int msaa_samples = 4;   ///< multisampling of the window (0 is faster on a software renderer)
  double max_fps = 60.0;
  std::string title = "cmpc view";
};

class Viewer {
 public:
  /// Opens the window (needs a display). Throws RenderError when GLFW or the window fails.
  explicit Viewer(const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// (Re)creates MuJoCo's scene and GPU context for a model; call after every new model (reset).
  void attach(mjModel* m);
  bool should_close() const;
  /// Processes window events; returns the keys pressed (or repeating) since the last call, in
  /// order.
  std::vector<KeyPress> poll_keys();
  /// The first connected gamepad with a standard mapping, if any.
  std::optional<GamepadState> gamepad() const;
  /// Draws a frame: the scene, the plan (`telemetry`, may be null), the status overlay (two
  /// columns, top left), the help panel (two columns, top right; empty: none) and a bottom-left
  /// line.
  void draw(const mjModel* m, mjData* d, const ControllerTelemetry* telemetry, const std::string& labels,
            const std::string& values, const std::string& help_keys, const std::string& help_what,
            const std::string& bottom);
  /// Waits so that frames are at most max_fps apart.
  void pace();
  DrawOptions& draw_options() { return draw_; }

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_mouse_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);

  ViewerOptions options_;
  GLFWwindow* window_ = nullptr;
  const mjModel* model_ = nullptr;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  bool attached_ = false;
  DrawOptions draw_;
  std::vector<KeyPress> pending_;
  bool left_down_ = false, right_down_ = false;
  double last_x_ = 0, last_y_ = 0;
  double last_frame_s_ = 0;
};

}  // namespace cmpc::sim
