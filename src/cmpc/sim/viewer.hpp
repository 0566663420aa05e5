#pragma once
// The interactive viewer's window (`cmpc view`): a GLFW window with MuJoCo's renderer, a camera
// that follows the trunk (mouse: left drag rotates, right drag pans, wheel zooms), the controller's
// plan drawn into the scene (render.hpp), a status overlay and a help panel. Key presses and the
// first connected gamepad are read here and handed on as GLFW codes (input.hpp); what they mean
// is the app's (src/app/teleop.hpp). This file knows GLFW, the teleoperation logic does not.
//
// Keeping up with real time: the scene is drawn into MuJoCo's off-screen buffer at a quality level
// (render_quality: shadows, reflections, resolution) and scaled up into the window, where the text
// is drawn at full resolution. A RenderGovernor picks the level from the real-time factor it
// measures, so that a software renderer (Mesa's llvmpipe under Xvfb) still runs at real time.
#include <array>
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
  int msaa_samples = 4;   ///< multisampling of the scene at the full quality level (off below it)
  double max_fps = 60.0;
  std::string title = "cmpc view";
};

/// What one quality level draws. Level 0 is full quality; each level after it is cheaper.
struct RenderQuality {
  bool multisampling = true;      ///< ViewerOptions::msaa_samples (false: none)
  bool shadows = true;
  bool reflections = true;
  double resolution_scale = 1.0;  ///< of the window's size, in each direction (then scaled up)
};
inline constexpr int kRenderLevels = 6;
/// 0 full; 1 no multisampling; 2 also no shadows or reflections; 3 also 70 % resolution; 4 50 %;
/// 5 35 %. On Mesa's llvmpipe each level costs roughly a third to a half of the one before.
RenderQuality render_quality(int level);
/// A short name of the level for the overlay ("full", "no MSAA", "no shadows", "70% res", ...).
const char* render_quality_name(int level);

/// Chooses the render quality level from how the frames kept up (a state machine over windows of
/// wall time; no GL). Each window_s of wall time spent running (not paused) closes a window with
/// its real-time factor RTF = simulated / wall time, its frame rate and its drawing time per frame:
///   - behind (RTF below low_fraction x target) or slower than min_fps: one level cheaper, two
///     when RTF is below half of that;
///   - keeping up (RTF at least high_fraction x target) for hold_s since the last change, with
///     room for a level up_cost_ratio times as costly to draw at up_fps: one level better, unless
///     that level fell behind within the last retry_s (no flicker between two levels).
/// The first level is start_level: a cheap one, so that a slow machine keeps up from the start
/// and a fast one climbs to full quality within a few hold_s. adapt false: it stays there.
class RenderGovernor {
 public:
  struct Params {
    double target_rtf = 1.0;        ///< the speed asked for (`cmpc view --speed`)
    double window_s = 0.5;
    double low_fraction = 0.95;
    double high_fraction = 0.98;
    double min_fps = 12.0;
    double up_fps = 24.0;
    double up_cost_ratio = 3.0;
    double hold_s = 2.0;
    double retry_s = 20.0;
    int start_level = 3;
    bool adapt = true;
    int settling_frames = 1;        ///< frames not counted at a new level (llvmpipe compiles shaders)
  };
  explicit RenderGovernor(const Params& params);

  /// One frame: wall_s of wall time in which sim_s of simulated time was run, draw_s of it spent
  /// drawing. Frames while paused (running false) are not counted.
  void frame(double wall_s, double sim_s, double draw_s, bool running);
  int level() const { return level_; }
  /// RTF of the last closed window; negative before the first.
  double realtime_factor() const { return rtf_; }
  /// Wall time spent at each level so far (running frames only).
  const std::array<double, kRenderLevels>& time_at_level_s() const { return time_at_level_s_; }

 private:
  void close_window();

  Params p_;
  int level_ = 0;
  double rtf_ = -1.0;
  double window_wall_s_ = 0.0, window_sim_s_ = 0.0, window_draw_s_ = 0.0;
  int window_frames_ = 0;
  int settling_frames_ = 0;
  double clock_s_ = 0.0;               ///< running wall time since construction
  double last_change_s_ = 0.0;
  std::array<double, kRenderLevels> fell_behind_at_s_;  ///< when each level last fell behind
  std::array<double, kRenderLevels> time_at_level_s_{};
};

class Viewer {
 public:
  /// Opens the window (needs a display). Throws RenderError when GLFW or the window fails.
  explicit Viewer(const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// (Re)creates MuJoCo's scene and GPU context for a model; call after every new model (reset).
  /// Sets the model's visual-only off-screen buffer size and samples (m->vis) to the window's.
  void attach(mjModel* m);
  bool should_close() const;
  /// Processes window events; returns the keys pressed (or repeating) since the last call, in
  /// order.
  std::vector<KeyPress> poll_keys();
  /// The first connected gamepad with a standard mapping, if any.
  std::optional<GamepadState> gamepad() const;
  /// Draws a frame at quality `level` (render_quality): the scene, the plan (`telemetry`, may be
  /// null), the status overlay (two columns, top left), the help panel (two columns, top right;
  /// empty: none) and a bottom-left line. Reads m and d, changes neither.
  void draw(const mjModel* m, mjData* d, const ControllerTelemetry* telemetry, const std::string& labels,
            const std::string& values, const std::string& help_keys, const std::string& help_what,
            const std::string& bottom, int level = 0);
  /// Waits so that frames are at most max_fps apart.
  void pace();
  DrawOptions& draw_options() { return draw_; }

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_mouse_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);

  void make_context(int samples);

  ViewerOptions options_;
  GLFWwindow* window_ = nullptr;
  mjModel* model_ = nullptr;
  int context_samples_ = 0;  ///< multisampling of the off-screen buffer the scene is drawn into
  bool context_made_ = false;  ///< made at the first draw, at its level's multisampling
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
