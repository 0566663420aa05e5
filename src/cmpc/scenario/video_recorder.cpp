#include "cmpc/scenario/video_recorder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cmpc/sim/simulation.hpp"

namespace cmpc::scenario {

const std::string& make_video_folder(const std::string& video_path) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(video_path).parent_path();
  std::error_code ec;
  if (folder.empty() || fs::is_directory(folder, ec)) return video_path;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder, ec))
    throw sim::RenderError("cannot create the folder " + folder.string() + " for the video" +
                           (ec ? ": " + ec.message() : std::string(": a file of that name is in the way")));
  return video_path;
}

VideoRecorder::VideoRecorder(const VideoOptions& o)
    : options_(o), context_("auto"), encoder_(make_video_folder(o.path), o.width, o.height, o.fps) {
  total_frames_ = std::max(1, static_cast<int>(std::ceil(o.duration_s * o.fps - 1e-6)));
}

TickHook VideoRecorder::hook() {
  return [this](Session& session) { on_tick(session); };
}

void VideoRecorder::on_tick(Session& session) {
  const TickSample& k = session.last_tick();
  if (k.telemetry.mpc_solved_this_tick) last_mpc_us_ = k.telemetry.mpc_solve_us;
  // frame k shows the state at t = k / fps (the first tick at or after it)
  if (static_cast<double>(next_frame_) / options_.fps > k.t_s + 1e-6) return;
  const auto start = std::chrono::steady_clock::now();
  sim::Simulation& sim = session.simulation();
  if (!renderer_) renderer_ = std::make_unique<sim::FrameRenderer>(sim.model(), options_.width, options_.height);
  labels_.clear();
  values_.clear();
  if (options_.overlay) {
    sim::OverlayInputs in;
    in.t_s = k.t_s;
    in.height_above_terrain_m = k.height_above_terrain_m;
    in.last_mpc_solve_us = last_mpc_us_;
    sim::video_overlay(in, k.command, k.truth, k.telemetry, labels_, values_);
  }
  renderer_->render(sim.model(), sim.data(), &k.telemetry, labels_, values_, rgb_);
  encoder_.write_frame(rgb_);
  ++next_frame_;
  busy_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_progress(false);
}

double VideoRecorder::render_fps() const { return busy_s_ > 0 ? encoder_.frames() / busy_s_ : 0.0; }

void VideoRecorder::print_progress(bool final) {
  if (!options_.progress) return;
  const auto now = std::chrono::steady_clock::now();
  const bool tty = isatty(STDERR_FILENO);
  // on a terminal redraw at most 10 times a second; in a log, one line at the end
  if (!final && (!tty || now - last_print_ < std::chrono::milliseconds(100))) return;
  last_print_ = now;
  const int done = encoder_.frames();
  const int total = std::max(total_frames_, done);
  constexpr int kWidth = 30;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "%svideo [%s%s] %d/%d frames, %.1f fps rendering (%s)%s", tty ? "\r" : "",
               std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done, total, render_fps(),
               std::string(context_.backend_name()).c_str(), final ? "\n" : "");
  std::fflush(stderr);
}

void VideoRecorder::finish() {
  print_progress(true);
  encoder_.finish();
}

}  // namespace cmpc::scenario
