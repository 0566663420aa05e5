#pragma once
// `cmpc run --video FILE.mp4`: a run-loop hook (RunOptions::on_tick) that renders the simulation
// off-screen every 1/fps s of simulated time, with the camera following the trunk, the MPC forces
// and footholds drawn in and a status overlay, and pipes the frames to ffmpeg. It shows a
// progress bar on stderr. Rendering happens in the hook, outside the controller tick.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cmpc/scenario/runner.hpp"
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

  /// The run-loop hook: renders a frame when the simulated time reaches the next 1/fps s.
  void on_tick(sim::Simulation& sim, const TickView& view);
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
