#pragma once
// `cmpc run --video FILE.mp4`: renders a Session's simulation off-screen every 1/fps s of
// simulated time, with the camera following the trunk, the MPC forces and footholds drawn in and
// a status overlay, and pipes the frames to ffmpeg. It shows a progress bar on stderr. Called
// after each tick (RunOptions::on_tick), outside the controller tick.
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
};

class VideoRecorder {
 public:
  /// Creates the off-screen GL context and starts ffmpeg; throws sim::RenderError when either is
  /// unavailable, before any simulation runs.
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
