#include "cmpc/sim/render.hpp"

#include <EGL/egl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "cmpc/sim/mjcf_builder.hpp"
#include "cmpc/math/units.hpp"

extern char** environ;

namespace cmpc::sim {

// --- off-screen context ----------------------------------------------------------------------

namespace {

/// A library opened with dlopen; closed (and so unloaded) unless released.
struct Library {
  void* handle = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
  bool open(std::initializer_list<const char*> names, std::string& error) {
    for (const char* n : names) {
      handle = dlopen(n, RTLD_NOW | RTLD_GLOBAL);
      if (handle) return true;
    }
    const char* e = dlerror();
    error = e ? e : "not found";
    return false;
  }
  template <typename F>
  F symbol(const char* name) const {
    return reinterpret_cast<F>(dlsym(handle, name));
  }
};

struct EglApi {
  decltype(&eglGetDisplay) get_display = nullptr;
  decltype(&eglInitialize) initialize = nullptr;
  decltype(&eglChooseConfig) choose_config = nullptr;
  decltype(&eglBindAPI) bind_api = nullptr;
  decltype(&eglCreateContext) create_context = nullptr;
  decltype(&eglMakeCurrent) make_current = nullptr;
  decltype(&eglDestroyContext) destroy_context = nullptr;
  decltype(&eglTerminate) terminate = nullptr;
  decltype(&eglGetError) get_error = nullptr;
  bool load(const Library& lib) {
    get_display = lib.symbol<decltype(get_display)>("eglGetDisplay");
    initialize = lib.symbol<decltype(initialize)>("eglInitialize");
    choose_config = lib.symbol<decltype(choose_config)>("eglChooseConfig");
    bind_api = lib.symbol<decltype(bind_api)>("eglBindAPI");
    create_context = lib.symbol<decltype(create_context)>("eglCreateContext");
    make_current = lib.symbol<decltype(make_current)>("eglMakeCurrent");
    destroy_context = lib.symbol<decltype(destroy_context)>("eglDestroyContext");
    terminate = lib.symbol<decltype(terminate)>("eglTerminate");
    get_error = lib.symbol<decltype(get_error)>("eglGetError");
    return get_display && initialize && choose_config && bind_api && create_context && make_current &&
           destroy_context && terminate && get_error;
  }
};

struct OsmesaApi {
  decltype(&OSMesaCreateContextExt) create_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  bool load(const Library& lib) {
    create_context = lib.symbol<decltype(create_context)>("OSMesaCreateContextExt");
    make_current = lib.symbol<decltype(make_current)>("OSMesaMakeCurrent");
    destroy_context = lib.symbol<decltype(destroy_context)>("OSMesaDestroyContext");
    return create_context && make_current && destroy_context;
  }
};

std::string hex(unsigned v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

}  // namespace

struct OffscreenContext::Impl {
  GlBackend backend = GlBackend::kEgl;
  Library lib;
  EglApi egl;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext egl_context = EGL_NO_CONTEXT;
  OsmesaApi osmesa;
  OSMesaContext osmesa_context = nullptr;
  std::vector<unsigned char> osmesa_buffer;  // OSMesa's default framebuffer (MuJoCo draws into its own FBO)

  /// EGL on Mesa's surfaceless platform; "" on success, else what failed.
  std::string try_egl() {
    std::string error;
    if (!lib.open({"libEGL.so.1", "libEGL.so"}, error)) return "cannot open libEGL: " + error;
    if (!egl.load(lib)) return "libEGL lacks a core EGL 1.4 function";
    setenv("EGL_PLATFORM", "surfaceless", 0);  // keeps a value the user set
    display = egl.get_display(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !egl.initialize(display, &major, &minor))
      return "eglInitialize failed (" + hex(egl.get_error()) + ", EGL_PLATFORM=" +
             (std::getenv("EGL_PLATFORM") ? std::getenv("EGL_PLATFORM") : "") + ")";
    const EGLint attributes[] = {EGL_RED_SIZE,   8,  EGL_GREEN_SIZE,      8,
                                 EGL_BLUE_SIZE,  8,  EGL_ALPHA_SIZE,      8,
                                 EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE,    8,
                                 EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!egl.choose_config(display, attributes, &config, 1, &count) || count < 1)
      return "no EGL config for desktop OpenGL (" + hex(egl.get_error()) + ")";
    if (!egl.bind_api(EGL_OPENGL_API)) return "eglBindAPI(EGL_OPENGL_API) failed";
    egl_context = egl.create_context(display, config, EGL_NO_CONTEXT, nullptr);
    if (egl_context == EGL_NO_CONTEXT) return "eglCreateContext failed (" + hex(egl.get_error()) + ")";
    if (!egl.make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context))
      return "eglMakeCurrent without a surface failed (" + hex(egl.get_error()) + ")";
    backend = GlBackend::kEgl;
    return "";
  }

  /// OSMesa (Mesa's off-screen library); "" on success, else what failed.
  std::string try_osmesa() {
    std::string error;
    if (!lib.open({"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}, error)) return "cannot open libOSMesa: " + error;
    if (!osmesa.load(lib)) return "libOSMesa lacks OSMesaCreateContextExt";
    osmesa_context = osmesa.create_context(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!osmesa_context) return "OSMesaCreateContextExt failed";
    constexpr int kSide = 64;
    osmesa_buffer.assign(kSide * kSide * 4, 0);
    if (!osmesa.make_current(osmesa_context, osmesa_buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide))
      return "OSMesaMakeCurrent failed";
    backend = GlBackend::kOsmesa;
    return "";
  }

  void release() {
    if (egl_context != EGL_NO_CONTEXT) {
      egl.make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl.destroy_context(display, egl_context);
      egl_context = EGL_NO_CONTEXT;
    }
    if (display != EGL_NO_DISPLAY) {
      egl.terminate(display);
      display = EGL_NO_DISPLAY;
    }
    if (osmesa_context) {
      osmesa.destroy_context(osmesa_context);
      osmesa_context = nullptr;
    }
    if (lib.handle) {
      dlclose(lib.handle);
      lib.handle = nullptr;
    }
  }
};

OffscreenContext::OffscreenContext(std::string_view backend) : impl_(std::make_unique<Impl>()) {
  std::string choice(backend);
  if (choice == "auto" && std::getenv("CMPC_GL_BACKEND") && *std::getenv("CMPC_GL_BACKEND"))
    choice = std::getenv("CMPC_GL_BACKEND");
  if (choice != "auto" && choice != "egl" && choice != "osmesa")
    throw RenderError("unknown OpenGL backend '" + choice + "' (expected auto, egl or osmesa)");
  std::string failures;
  if (choice == "auto" || choice == "egl") {
    const std::string e = impl_->try_egl();
    if (e.empty()) return;
    impl_->release();  // unloads libEGL, so that MuJoCo's loader can take OSMesa's functions
    failures += "EGL: " + e;
  }
  if (choice == "auto" || choice == "osmesa") {
    const std::string e = impl_->try_osmesa();
    if (e.empty()) return;
    impl_->release();
    failures += std::string(failures.empty() ? "" : "; ") + "OSMesa: " + e;
  }
  throw RenderError("no off-screen OpenGL context (" + failures +
                    "); install libegl-mesa0 and libgl1-mesa-dri, or libosmesa6");
}

OffscreenContext::~OffscreenContext() { impl_->release(); }

GlBackend OffscreenContext::backend() const { return impl_->backend; }

std::string_view OffscreenContext::backend_name() const {
  return impl_->backend == GlBackend::kEgl ? "egl (surfaceless)" : "osmesa";
}

// --- scene -----------------------------------------------------------------------------------

namespace {

/// The next free geom of the scene, initialised as an undecorated, unlit-independent marker; null
/// when the scene is full.
mjvGeom* next_geom(mjvScene* scene, int type, const float rgba[4]) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  mjvGeom* g = scene->geoms + scene->ngeom++;
  const mjtNum size[3] = {0.01, 0.01, 0.01};
  mjv_initGeom(g, type, size, nullptr, nullptr, rgba);
  g->category = mjCAT_DECOR;
  return g;
}

}  // namespace

void add_controller_geoms(const mjModel* m, const mjData* d, const ControllerTelemetry& tel,
                          const DrawOptions& opt, mjvScene* scene) {
  static constexpr float kForce[4] = {1.0f, 0.45f, 0.0f, 1.0f};  // orange: not the robot's red nor the grey ground
  static constexpr float kStance[4] = {0.1f, 0.8f, 0.2f, 0.8f};
  static constexpr float kSwing[4] = {1.0f, 0.6f, 0.0f, 0.8f};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int site = mj_name2id(m, mjOBJ_SITE, (std::string(kLegPrefix[leg]) + "_foot").c_str());
    if (opt.forces && site >= 0 && tel.contact_scheduled[leg]) {
      const mjtNum* p = d->site_xpos + 3 * site;
      const Vec3& f = tel.f_world_N[leg];
      if (f.norm() > 1.0) {
        if (mjvGeom* g = next_geom(scene, mjGEOM_ARROW, kForce)) {
          const Vec3 tip = Vec3(p[0], p[1], p[2]) + opt.force_scale_m_per_N * f;
          mjv_makeConnector(g, mjGEOM_ARROW, opt.force_arrow_width_m, p[0], p[1], p[2], tip.x(), tip.y(), tip.z());
          g->emission = 0.6f;  // lit or in shadow, the arrow keeps its colour
          g->specular = 0.0f;
        }
      }
    }
    if (opt.footholds) {
      const Vec3& h = tel.foothold_world_m[leg];
      if (!h.allFinite() || h.isZero()) continue;
      if (mjvGeom* g = next_geom(scene, mjGEOM_CYLINDER, tel.contact_scheduled[leg] ? kStance : kSwing)) {
        g->size[0] = g->size[1] = 0.035f;
        g->size[2] = 0.003f;
        g->pos[0] = static_cast<float>(h.x());
        g->pos[1] = static_cast<float>(h.y());
        g->pos[2] = static_cast<float>(h.z() + 0.004);
      }
    }
  }
}

mjvCamera trunk_tracking_camera(const mjModel* m, double distance_m) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  if (trunk >= 0) {
    cam.type = mjCAMERA_TRACKING;
    cam.trackbodyid = trunk;
  }
  cam.distance = distance_m;
  cam.azimuth = 135.0;   // behind-left of a robot walking along +x
  cam.elevation = -20.0;
  return cam;
}

FrameRenderer::FrameRenderer(mjModel* m, int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16) throw RenderError("frame size " + std::to_string(width) + "x" +
                                                   std::to_string(height) + " is too small");
  // the off-screen buffer is exactly the frame: a larger one costs time on a software renderer
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, 2000);
  mjr_makeContext(m, &context_, mjFONTSCALE_100);
  if (!context_.offFBO) {
    mjv_freeScene(&scene_);
    mjr_freeContext(&context_);
    throw RenderError("MuJoCo could not create its off-screen framebuffer");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  camera_ = trunk_tracking_camera(m);
}

FrameRenderer::~FrameRenderer() {
  mjv_freeScene(&scene_);
  mjr_freeContext(&context_);
}

void FrameRenderer::render(const mjModel* m, mjData* d, const ControllerTelemetry* telemetry,
                           const std::string& labels, const std::string& values,
                           std::vector<std::uint8_t>& rgb) {
  const mjrRect viewport = {0, 0, width_, height_};
  mjv_updateScene(m, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (telemetry) add_controller_geoms(m, d, *telemetry, draw_, &scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (!labels.empty() || !values.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(), &context_);
  rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context_);
  // GL rows run bottom to top: flip in place
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(rgb.begin() + y * row, rgb.begin() + (y + 1) * row, rgb.begin() + (height_ - 1 - y) * row);
}

void status_overlay(const OverlayInputs& in, const OperatorCommand& cmd, const BodyState& truth,
                    const ControllerTelemetry& tel, std::string& labels, std::string& values) {
  const Eigen::Matrix3d Rz_t = Eigen::AngleAxisd(truth.rpy_rad.z(), Vec3::UnitZ()).toRotationMatrix().transpose();
  const Vec3 v = Rz_t * truth.v_world_mps;
  char rtf[48] = "";
  if (in.realtime_factor >= 0.0) std::snprintf(rtf, sizeof rtf, "   %.2fx real time", in.realtime_factor);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%.2f s%s\n%s%s\n%+.2f  %+.2f m/s  %+.0f deg/s\n%+.2f  %+.2f m/s  %+.0f deg/s\n%.2f m\n%.0f us\n",
                in.t_s, rtf, std::string(gait_name(tel.gait)).c_str(), tel.standing_up ? " (standing up)" : "",
                cmd.vx_mps, cmd.vy_mps, cmd.yaw_rate_radps * kRadToDeg, v.x(), v.y(),
                truth.omega_world_radps.z() * kRadToDeg, in.height_above_terrain_m, in.last_mpc_solve_us);
  values = buf;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::snprintf(buf, sizeof buf, "%s %s / %s%s", kLegPrefix[leg], tel.contact_scheduled[leg] ? "stance" : "swing",
                  tel.touchdown_detected[leg] ? "touch" : "air", leg + 1 < kNumLegs ? "\n" : "");
    values.append(buf);
  }
  labels = "time\ngait\ncommand vx vy yaw\nactual vx vy yaw\nheight above terrain\nMPC solve\nfeet (plan / sensed)\n\n\n";
}

void status_overlay(double t_s, const OperatorCommand& cmd, const BodyState& truth, const ControllerTelemetry& tel,
                    double last_mpc_solve_us, std::string& labels, std::string& values) {
  OverlayInputs in;
  in.t_s = t_s;
  in.height_above_terrain_m = truth.p_world_m.z();
  in.last_mpc_solve_us = last_mpc_solve_us;
  status_overlay(in, cmd, truth, tel, labels, values);
}

void video_overlay(const OverlayInputs& in, const OperatorCommand& cmd, const BodyState& truth,
                   const ControllerTelemetry& tel, std::string& labels, std::string& values) {
  const Eigen::Matrix3d Rz_t = Eigen::AngleAxisd(truth.rpy_rad.z(), Vec3::UnitZ()).toRotationMatrix().transpose();
  const Vec3 v = Rz_t * truth.v_world_mps;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.2f s  %s%s\n%+.2f m/s (cmd %+.2f)\n%+.0f deg/s (cmd %+.0f)\n%.2f m", in.t_s,
                std::string(gait_name(tel.gait)).c_str(), tel.standing_up ? " (standing up)" : "", v.x(), cmd.vx_mps,
                truth.omega_world_radps.z() * kRadToDeg, cmd.yaw_rate_radps * kRadToDeg, in.height_above_terrain_m);
  values = buf;
  labels = "time\nforward\nyaw rate\nheight";
}

PixelStats pixel_stats(const std::vector<std::uint8_t>& pixels) {
  PixelStats s;
  if (pixels.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (std::uint8_t v : pixels) {
    sum += v;
    sq += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(pixels.size());
  s.mean = sum / n;
  s.variance = std::max(0.0, sq / n - s.mean * s.mean);
  return s;
}

// --- ffmpeg ----------------------------------------------------------------------------------

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string candidate = dir.empty() ? std::string(".") : dir;
    candidate.append("/").append(program);
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  if (width % 2 || height % 2)
    throw RenderError("video size " + std::to_string(width) + "x" + std::to_string(height) +
                      " must be even in both directions (H.264, yuv420p)");
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) throw RenderError("ffmpeg is not on PATH (Debian: apt-get install ffmpeg)");
  int fds[2];
  if (pipe(fds) != 0) throw RenderError(std::string("pipe: ") + std::strerror(errno));
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pixel_format", "rgb24", "-video_size", size,
                                   "-framerate", rate, "-i", "pipe:0", "-c:v", "libx264", "-preset", "veryfast",
                                   "-pix_fmt", "yuv420p", "-r", rate, "-movflags", "+faststart", path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  pid_t pid = -1;
  // "-nostdin" keeps ffmpeg from reading keys from our terminal; its input is the pipe (pipe:0)
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    throw RenderError("cannot start " + ffmpeg + ": " + std::strerror(rc));
  }
  fd_ = fds[1];
  pid_ = pid;
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg makes write() fail with EPIPE instead
}

VideoEncoder::~VideoEncoder() {
  try {
    finish();
  } catch (const RenderError&) {
  }
}

void VideoEncoder::write_frame(const std::vector<std::uint8_t>& rgb) {
  if (fd_ < 0) throw RenderError("video " + path_ + " is already finished");
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 3;
  if (rgb.size() != bytes) throw RenderError("video frame of " + std::to_string(rgb.size()) + " bytes, expected " +
                                             std::to_string(bytes));
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = write(fd_, rgb.data() + done, bytes - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw RenderError("ffmpeg stopped accepting frames for " + path_ + " (" + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  if (pid_ < 0) return;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RenderError("ffmpeg failed to write " + path_ + " (exit status " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
}

}  // namespace cmpc::sim
