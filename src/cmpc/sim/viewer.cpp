#include "cmpc/sim/viewer.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace cmpc::sim {

// --- the window --------------------------------------------------------------------------------

namespace {

/// Two text columns cut, at line ends, into panels that each fit in one MuJoCo overlay.
std::vector<std::pair<std::string, std::string>> split_overlay(const std::string& left, const std::string& right) {
  std::vector<std::pair<std::string, std::string>> panels(1);
  std::size_t a = 0, b = 0;
  while (a < left.size() || b < right.size()) {
    const std::size_t ea = std::min(left.find('\n', a), left.size());
    const std::size_t eb = std::min(right.find('\n', b), right.size());
    const std::string l = left.substr(a, ea - a) + "\n", r = right.substr(b, eb - b) + "\n";
    if (panels.back().first.size() + l.size() >= mjMAXOVERLAY || panels.back().second.size() + r.size() >= mjMAXOVERLAY)
      panels.emplace_back();
    panels.back().first += l;
    panels.back().second += r;
    a = std::min(ea + 1, left.size());
    b = std::min(eb + 1, right.size());
    if (ea >= left.size() && eb >= right.size()) break;
  }
  return panels;
}

}  // namespace

// --- render quality ----------------------------------------------------------------------------

RenderQuality render_quality(int level) {
  static constexpr double kScale[kRenderLevels] = {1.0, 1.0, 1.0, 0.7, 0.5, 0.35};
  RenderQuality q;
  q.multisampling = level <= 0;
  q.shadows = q.reflections = level <= 1;
  q.resolution_scale = kScale[std::clamp(level, 0, kRenderLevels - 1)];
  return q;
}

const char* render_quality_name(int level) {
  static constexpr const char* kNames[kRenderLevels] = {"full", "no MSAA", "no shadows", "70% res", "50% res",
                                                        "35% res"};
  return kNames[std::clamp(level, 0, kRenderLevels - 1)];
}

RenderGovernor::RenderGovernor(const Params& p)
    : p_(p), level_(std::clamp(p.start_level, 0, kRenderLevels - 1)), settling_frames_(p.settling_frames) {
  fell_behind_at_s_.fill(-1e9);
}

void RenderGovernor::frame(double wall_s, double sim_s, double draw_s, bool running) {
  if (!running || wall_s <= 0.0) return;
  clock_s_ += wall_s;
  time_at_level_s_[level_] += wall_s;
  if (settling_frames_ > 0) {  // the first frame at a level compiles its shaders (llvmpipe): not counted
    --settling_frames_;
    return;
  }
  window_wall_s_ += wall_s;
  window_sim_s_ += sim_s;
  window_draw_s_ += draw_s;
  ++window_frames_;
  if (window_wall_s_ >= p_.window_s - 1e-9) close_window();
}

void RenderGovernor::close_window() {
  rtf_ = window_sim_s_ / window_wall_s_;
  const double fps = window_frames_ / window_wall_s_;
  const double draw_per_frame_s = window_draw_s_ / window_frames_;
  const double other_per_frame_s = std::max(0.0, window_wall_s_ / window_frames_ - draw_per_frame_s);
  window_wall_s_ = window_sim_s_ = window_draw_s_ = 0.0;
  window_frames_ = 0;
  if (!p_.adapt) return;
  const double low = p_.low_fraction * p_.target_rtf;
  if (rtf_ < low || fps < p_.min_fps) {
    fell_behind_at_s_[level_] = clock_s_;
    const int step = rtf_ < 0.5 * low ? 2 : 1;
    if (level_ + 1 < kRenderLevels) {
      level_ = std::min(level_ + step, kRenderLevels - 1);
      last_change_s_ = clock_s_;
      settling_frames_ = p_.settling_frames;
    }
    return;
  }
  // the frame one level up: drawing up_cost_ratio times as long, the rest (simulation) the same
  const double up_frame_s = p_.up_cost_ratio * draw_per_frame_s + other_per_frame_s;
  const bool room = rtf_ >= p_.high_fraction * p_.target_rtf && up_frame_s <= 1.0 / p_.up_fps;
  if (room && level_ > 0 && clock_s_ - last_change_s_ >= p_.hold_s &&
      clock_s_ - fell_behind_at_s_[level_ - 1] >= p_.retry_s) {
    --level_;
    last_change_s_ = clock_s_;
    settling_frames_ = p_.settling_frames;
  }
}

// --- the window ----------------------------------------------------------------------------------

Viewer::Viewer(const ViewerOptions& o) : options_(o) {
  if (!glfwInit())
    throw RenderError("cannot open a window: glfwInit failed (no display? DISPLAY=" +
                      std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") +
                      "; for a virtual display: Xvfb :99 & DISPLAY=:99 cmpc view)");
  glfwWindowHint(GLFW_SAMPLES, 0);  // the scene is multisampled off-screen, then copied in
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw RenderError("cannot create a " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                      " OpenGL window (GLFW)");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, &Viewer::on_key);
  glfwSetMouseButtonCallback(window_, &Viewer::on_mouse_button);
  glfwSetCursorPosCallback(window_, &Viewer::on_cursor);
  glfwSetScrollCallback(window_, &Viewer::on_scroll);
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_defaultCamera(&camera_);
  last_frame_s_ = glfwGetTime();
}

Viewer::~Viewer() {
  if (attached_) mjv_freeScene(&scene_);
  if (context_made_) mjr_freeContext(&context_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void Viewer::make_context(int samples) {
  if (context_made_) mjr_freeContext(&context_);
  // the off-screen buffer holds the scene at the window's size (visual-only model settings)
  int width = options_.width, height = options_.height;
  glfwGetFramebufferSize(window_, &width, &height);
  model_->vis.global.offwidth = std::max(width, 64);
  model_->vis.global.offheight = std::max(height, 64);
  model_->vis.quality.offsamples = samples;
  mjr_defaultContext(&context_);
  mjr_makeContext(model_, &context_, mjFONTSCALE_100);
  context_samples_ = samples;
  context_made_ = true;
}

void Viewer::attach(mjModel* m) {
  const bool keep_camera = attached_;
  const mjvCamera previous = camera_;
  if (attached_) mjv_freeScene(&scene_);
  mjv_makeScene(m, &scene_, 4000);
  model_ = m;
  if (context_made_) make_context(context_samples_);  // a new model: its meshes and textures
  attached_ = true;
  camera_ = trunk_tracking_camera(m, 2.5);
  if (keep_camera) {
    camera_.azimuth = previous.azimuth;
    camera_.elevation = previous.elevation;
    camera_.distance = previous.distance;
  }
}

bool Viewer::should_close() const { return glfwWindowShouldClose(window_); }

std::vector<KeyPress> Viewer::poll_keys() {
  glfwPollEvents();
  std::vector<KeyPress> out;
  out.swap(pending_);
  return out;
}

std::optional<GamepadState> Viewer::gamepad() const {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    GLFWgamepadstate s;
    if (!glfwJoystickIsGamepad(j) || !glfwGetGamepadState(j, &s)) continue;
    GamepadState g;
    for (int a = 0; a <= GLFW_GAMEPAD_AXIS_LAST && a < static_cast<int>(g.axes.size()); ++a) g.axes[a] = s.axes[a];
    for (int b = 0; b <= GLFW_GAMEPAD_BUTTON_LAST && b < static_cast<int>(g.buttons.size()); ++b)
      g.buttons[b] = s.buttons[b];
    return g;
  }
  return std::nullopt;
}

void Viewer::draw(const mjModel* m, mjData* d, const ControllerTelemetry* telemetry, const std::string& labels,
                  const std::string& values, const std::string& help_keys, const std::string& help_what,
                  const std::string& bottom, int level) {
  if (!attached_) return;
  const RenderQuality q = render_quality(level);
  const int samples = q.multisampling ? options_.msaa_samples : 0;
  if (!context_made_ || samples != context_samples_) make_context(samples);  // the first frame, or a new level
  mjrRect window = {0, 0, 0, 0};
  glfwGetFramebufferSize(window_, &window.width, &window.height);
  if (window.width < 1 || window.height < 1) return;  // minimised
  // the scene at the level's resolution in the off-screen buffer (at most its size), scaled up
  const double scale = std::min({q.resolution_scale, static_cast<double>(context_.offWidth) / window.width,
                                 static_cast<double>(context_.offHeight) / window.height});
  const mjrRect scene_rect = {0, 0, std::max(16, static_cast<int>(window.width * scale + 0.5)),
                              std::max(16, static_cast<int>(window.height * scale + 0.5))};
  scene_.flags[mjRND_SHADOW] = q.shadows;
  scene_.flags[mjRND_REFLECTION] = q.reflections;
  mjv_updateScene(m, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (telemetry) add_controller_geoms(m, d, *telemetry, draw_, &scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(scene_rect, &scene_, &context_);
  mjr_blitBuffer(scene_rect, window, 1, 0, &context_);  // linear filtering when scaled
  mjr_setBuffer(mjFB_WINDOW, &context_);
  if (!labels.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, window, labels.c_str(), values.c_str(), &context_);
  if (!help_keys.empty()) {
    // MuJoCo draws at most mjMAXOVERLAY characters per overlay: the help goes in two panels
    const auto panels = split_overlay(help_keys, help_what);
    const int grid[2] = {mjGRID_TOPRIGHT, mjGRID_BOTTOMRIGHT};
    for (std::size_t i = 0; i < panels.size() && i < 2; ++i)
      mjr_overlay(mjFONT_NORMAL, grid[i], window, panels[i].first.c_str(), panels[i].second.c_str(), &context_);
  }
  if (!bottom.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, window, bottom.c_str(), nullptr, &context_);
  glfwSwapBuffers(window_);
}

void Viewer::pace() {
  const double period = options_.max_fps > 0 ? 1.0 / options_.max_fps : 0.0;
  const double wait = last_frame_s_ + period - glfwGetTime();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  last_frame_s_ = glfwGetTime();
}

void Viewer::on_key(GLFWwindow* w, int key, int, int action, int mods) {
  auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_RELEASE) return;
  self->pending_.push_back({key, mods, action == GLFW_REPEAT});
}

void Viewer::on_mouse_button(GLFWwindow* w, int button, int action, int) {
  auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) self->left_down_ = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) self->right_down_ = down;
  glfwGetCursorPos(w, &self->last_x_, &self->last_y_);
}

void Viewer::on_cursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  const double dx = x - self->last_x_, dy = y - self->last_y_;
  self->last_x_ = x;
  self->last_y_ = y;
  if ((!self->left_down_ && !self->right_down_) || !self->attached_) return;
  int width = 1, height = 1;
  glfwGetWindowSize(w, &width, &height);
  const int action = self->left_down_ ? mjMOUSE_ROTATE_V : mjMOUSE_MOVE_H;
  mjv_moveCamera(self->model_, action, dx / height, dy / height, &self->scene_, &self->camera_);
}

void Viewer::on_scroll(GLFWwindow* w, double, double dy) {
  auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
  if (self->attached_) mjv_moveCamera(self->model_, mjMOUSE_ZOOM, 0, -0.05 * dy, &self->scene_, &self->camera_);
}

}  // namespace cmpc::sim
