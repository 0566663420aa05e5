#pragma once
// Drawing the simulated robot with MuJoCo's renderer, without a window: an off-screen OpenGL
// context (Mesa's software renderer is enough), a scene renderer whose camera follows the trunk,
// the controller's plan drawn into the scene (MPC forces as arrows, planned footholds as discs),
// and an ffmpeg pipe that encodes RGB frames to a video file.
//
// Off-screen contexts: EGL on the surfaceless platform (EGL_PLATFORM=surfaceless is set here when
// the variable is unset) or, when EGL is not available, OSMesa. Both libraries are opened at run
// time (dlopen), not linked: MuJoCo 2.2.2 picks its GL function loader by which GL libraries the
// process has loaded, and with libEGL loaded it never takes OSMesa's. CMPC_GL_BACKEND=egl|osmesa
// forces a backend.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "cmpc/control/io.hpp"

namespace cmpc::sim {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class GlBackend { kEgl, kOsmesa };

/// A current OpenGL context with no window and no display. One per thread at a time.
class OffscreenContext {
 public:
  /// `backend`: "auto" (EGL, then OSMesa), "egl" or "osmesa"; "auto" honours CMPC_GL_BACKEND.
  /// Throws RenderError naming what failed for each backend tried.
  explicit OffscreenContext(std::string_view backend = "auto");
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  GlBackend backend() const;
  std::string_view backend_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Drawing options shared by the video and the viewer.
struct DrawOptions {
  bool forces = true;             ///< MPC forces as arrows from the feet
  bool footholds = true;          ///< planned footholds as discs on the ground
  /// Arrow length per newton: a standing Cheetah 3 foot (~110 N) gets a 0.28 m arrow, a trotting
  /// one (~220 N) 0.55 m, about its leg's length, so that the arrows stand out of the legs.
  double force_scale_m_per_N = 1.0 / 400.0;
  double force_arrow_width_m = 0.022;  ///< shaft radius of the force arrows
};

/// Adds the controller's plan to a scene already filled by mjv_updateScene: one arrow per foot in
/// stance along its MPC force (world frame, from the foot; bright and unshaded, so that it shows
/// against the robot and the ground), one disc per planned foothold (green for feet in stance,
/// orange in swing). Geoms beyond the scene's capacity are skipped.
void add_controller_geoms(const mjModel* m, const mjData* d, const ControllerTelemetry& telemetry,
                          const DrawOptions& options, mjvScene* scene);

/// A free camera that follows the trunk body (MuJoCo's tracking camera), seen from behind-left.
mjvCamera trunk_tracking_camera(const mjModel* m, double distance_m = 2.8);

/// Renders a model into an RGB buffer (rows top to bottom) with a camera that follows the trunk,
/// the controller's plan and an optional text overlay. Needs a current GL context (an
/// OffscreenContext) for its whole life. Sets the model's off-screen buffer size to the frame
/// size (m->vis.global.offwidth/offheight, a visual-only setting).
class FrameRenderer {
 public:
  FrameRenderer(mjModel* m, int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Draws one frame of (m, d); `telemetry` may be null (no plan drawn). `labels` and `values`
  /// are the two text columns of an overlay drawn top-left (see status_overlay); may be empty.
  /// `rgb` is resized to width*height*3.
  void render(const mjModel* m, mjData* d, const ControllerTelemetry* telemetry, const std::string& labels,
              const std::string& values, std::vector<std::uint8_t>& rgb);

  int width() const { return width_; }
  int height() const { return height_; }
  mjvCamera& camera() { return camera_; }
  DrawOptions& draw_options() { return draw_; }

 private:
  int width_, height_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  DrawOptions draw_;
};

/// What the text overlays show besides the tick's command, true state and telemetry.
struct OverlayInputs {
  double t_s = 0.0;                     ///< simulated time
  double height_above_terrain_m = 0.0;  ///< trunk COM above the terrain under it (TickSample's)
  double last_mpc_solve_us = 0.0;       ///< the last MPC update's wall-clock time
  double realtime_factor = -1.0;        ///< simulated / wall time (the viewer); < 0: not shown
};

/// The two text columns (labels, values) of the viewer's status overlay: time (and the real-time
/// factor), gait, commanded and actual heading-frame velocity and yaw rate, the trunk's height above
/// the terrain, the last MPC solve time and the contact state per foot (scheduled / detected).
void status_overlay(const OverlayInputs& in, const OperatorCommand& command, const BodyState& truth,
                    const ControllerTelemetry& telemetry, std::string& labels, std::string& values);
/// As above with the trunk's world z as its height (flat ground at z = 0) and no real-time factor.
void status_overlay(double t_s, const OperatorCommand& command, const BodyState& truth,
                    const ControllerTelemetry& telemetry, double last_mpc_solve_us, std::string& labels,
                    std::string& values);
/// The video's smaller overlay (four lines): time and gait, actual and commanded forward speed,
/// yaw rate, the trunk's height above the terrain.
void video_overlay(const OverlayInputs& in, const OperatorCommand& command, const BodyState& truth,
                   const ControllerTelemetry& telemetry, std::string& labels, std::string& values);

/// Mean and variance of the bytes of an image: a blank (one-colour) image has variance ~0.
struct PixelStats {
  double mean = 0.0, variance = 0.0;
};
PixelStats pixel_stats(const std::vector<std::uint8_t>& pixels);

/// The absolute path of `program` found on PATH, or "" when it is not there.
std::string find_on_path(const std::string& program);

/// Encodes RGB frames (rows top to bottom) into a video file with ffmpeg (H.264, yuv420p),
/// writing them to its standard input as raw video.
class VideoEncoder {
 public:
  /// Starts ffmpeg. Width and height must be even (yuv420p). Throws RenderError when ffmpeg is
  /// not on PATH or cannot be started.
  VideoEncoder(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();  ///< closes the pipe and waits (errors ignored: call finish() to see them)
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Writes one frame of width*height*3 bytes. Throws RenderError when ffmpeg has gone away.
  void write_frame(const std::vector<std::uint8_t>& rgb);
  /// Closes the pipe and waits for ffmpeg; throws RenderError when it failed.
  void finish();
  int frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_;
  int fd_ = -1;
  int pid_ = -1;
  int frames_ = 0;
};

}  // namespace cmpc::sim
