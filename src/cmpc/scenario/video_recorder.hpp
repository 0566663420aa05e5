#pragma once
// `cmpc run --video FILE.mp4`: renders a Session's simulation off-screen every 1/fps s of
// simulated time, with the camera following the trunk, the MPC forces and footholds drawn in and
// a small status overlay (sim::video_overlay; none with `overlay` false), and pipes the frames to
// ffmpeg. The video's folder is created when it does not exist (as `--out` does). It shows a
// progress bar on stderr. Called after each tick (RunOptions::on_tick), outside the controller
// tick; it reads the simulation and never changes it (the log is the same with or without video).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cmpc/scenario/runner.hpp"
#include "cmpc/scenario/session.hpp"
#include "cmpc/sim/render.hpp"

namespace cmpc::scenario {

struct VideoOptions {
  std::string path;          ///< output file (.mp4)
  int width = 640, height = 480;
  int fps = 30;
  double duration_s = 0.0;   ///< the scenario's, for the progress bar
  bool progress = true;      ///< progress bar on stderr
  bool overlay = true;       ///< the status text in the top-left corner (`--no-overlay`: none)
};

/// Creates the folder `video_path` goes into when it does not exist; returns video_path. Throws
/// sim::RenderError naming the folder when it cannot be created (e.g. a file of that name).
const std::string& make_video_folder(const std::string& video_path);

class VideoRecorder {
 public:
  /// Creates the video's folder and the off-screen GL context and starts ffmpeg; throws
  /// sim::RenderError when any of them fails, before any simulation runs.
  explicit VideoRecorder(const VideoOptions& options);

  /// After a tick: renders a frame when the tick's start time (session.last_tick().t_s) has
  /// reached the next 1/fps s; the frame shows the simulation as the tick left it, the overlay
  /// that tick's command, true state and telemetry.
  void on_tick(Session& session);
  /// A hook bound to this recorder, for RunOptions::on_tick.
  TickHook hook();
  /// Finishes the file (waits for ffmpeg); throws sim::RenderError when encoding failed.
  void finish();

  int frames() const { return encoder_.frames(); }
  /// Frames rendered and encoded per second of wall time.
  double render_fps() const;
  std::string_view backend_name() const { return context_.backend_name(); }

 private:
  void print_progress(bool final);

  VideoOptions options_;
  sim::OffscreenContext context_;
  sim::VideoEncoder encoder_;
  std::unique_ptr<sim::FrameRenderer> renderer_;
  std::vector<std::uint8_t> rgb_;
  std::string labels_, values_;
  long next_frame_ = 0;
  int total_frames_ = 0;
  double last_mpc_us_ = 0.0;
  double busy_s_ = 0.0;
  std::chrono::steady_clock::time_point last_print_{};
};

}  // namespace cmpc::scenario
