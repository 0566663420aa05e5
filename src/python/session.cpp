// cmpc.Command (the operator's command) and cmpc.Session (scenario/session.hpp): reset, step, the
// state of the last tick as numpy arrays, the fall test, operator pushes and off-screen rendering.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "cmpc/scenario/session.hpp"
#include "cmpc/sim/render.hpp"
#include "cmpc/sim/simulation.hpp"
#include "python/bindings.hpp"

namespace cmpc::python {

namespace sc = cmpc::scenario;

namespace {

GaitId gait_from(const std::string& name) {
  const auto g = parse_gait(name);
  if (!g) {
    std::string names;
    for (auto n : kGaitNames) names += (names.empty() ? "" : ", ") + std::string(n);
    throw py::value_error("Command: gait '" + name + "': expected one of " + names);
  }
  return *g;
}

void check_finite(double x, const char* field) {
  if (!std::isfinite(x)) throw py::value_error(std::string("Command: ") + field + ": expected a finite number");
}

OperatorCommand make_command(const std::string& gait, double vx, double vy, double yaw_rate, double height,
                             double swing, double width) {
  OperatorCommand c;
  c.gait = gait_from(gait);
  check_finite(c.vx_mps = vx, "vx_mps");
  check_finite(c.vy_mps = vy, "vy_mps");
  check_finite(c.yaw_rate_radps = yaw_rate, "yaw_rate_radps");
  check_finite(c.body_height_m = height, "body_height_m");
  check_finite(c.swing_height_m = swing, "swing_height_m");
  check_finite(c.stance_width_m = width, "stance_width_m");
  return c;
}

const char* status_name(sc::StepStatus s) {
  switch (s) {
    case sc::StepStatus::kOk: return "ok";
    case sc::StepStatus::kRunOver: return "run_over";
    case sc::StepStatus::kDiverged: return "diverged";
  }
  return "?";
}

/// One off-screen GL context per thread, made on the first render of that thread and kept.
sim::OffscreenContext& thread_context() {
  thread_local std::unique_ptr<sim::OffscreenContext> context;
  if (!context) context = std::make_unique<sim::OffscreenContext>("auto");
  return *context;
}

/// A Session with its lock and its renderer.
class PySession {
 public:
  PySession(const sc::Scenario& scenario, double stop_after_fall_s)
      : session_(scenario, sc::SessionOptions{stop_after_fall_s}) {}

  ~PySession() {
    // the renderer's GL objects belong to the context of the thread that made them
    if (renderer_ && render_thread_ != std::this_thread::get_id()) renderer_.release();  // leaked, not freed elsewhere
  }

  void reset(std::optional<std::uint64_t> seed) {
    py::gil_scoped_release release;
    std::lock_guard lock(mutex_);
    session_.reset(seed.value_or(session_.scenario().seed));
  }

  std::string step(py::handle command, int ticks) {
    if (ticks < 0) throw py::value_error("Session.step: ticks: expected an integer >= 0");
    const bool scheduled = command.is_none();
    const OperatorCommand c = scheduled ? OperatorCommand{} : command_from(command);
    sc::StepStatus s;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      s = scheduled ? session_.step_scheduled(ticks) : session_.step(c, ticks);
    }
    return status_name(s);
  }

  py::dict sample() {
    std::lock_guard lock(mutex_);
    const sc::TickSample& k = session_.last_tick();
    py::dict d = telemetry_dict(k.telemetry);
    d["t_s"] = k.t_s;
    d["command"] = k.command;
    double sensors[kSensorSize];
    sensors_to_array(k.sensors, sensors);
    d["sensors"] = vec_array(sensors, kSensorSize);
    d["truth"] = body_state_dict(k.truth);
    d["q_rad"] = vec_array(k.q_rad.data(), kNumJoints);
    d["dq_radps"] = vec_array(k.dq_radps.data(), kNumJoints);
    d["tau_Nm"] = vec_array(k.tau_Nm.data(), kNumJoints);
    d["foot_contacts"] = flags_array(k.foot_contacts);
    d["terrain_z_m"] = k.terrain_z_m;
    d["height_above_terrain_m"] = k.height_above_terrain_m;
    return d;
  }

  py::dict true_state() {
    std::lock_guard lock(mutex_);
    return body_state_dict(session_.true_state());
  }

  py::dict fall() {
    std::lock_guard lock(mutex_);
    py::dict d;
    d["fell"] = session_.fall().fell;
    d["time_s"] = session_.fall().time_s;
    d["reason"] = std::string(session_.fall().reason);
    d["armed"] = session_.fall_test_armed();
    return d;
  }

  void push(py::handle force, double duration_s) {
    const InArray f = checked_array(force, {3}, "Session.push: force_world_N");
    if (!(duration_s >= 0.0) || !std::isfinite(duration_s))
      throw py::value_error("Session.push: duration_s: expected a finite number >= 0");
    const Vec3 v(f.at(0), f.at(1), f.at(2));
    if (!v.allFinite()) throw py::value_error("Session.push: force_world_N: expected finite numbers");
    std::lock_guard lock(mutex_);
    session_.push(v, duration_s);
  }

  py::array render(int width, int height) {
    if (width < 16 || height < 16 || width > 4096 || height > 4096)
      throw py::value_error("Session.render: expected width and height from 16 to 4096 pixels");
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      thread_context();
      if (renderer_ && render_thread_ != std::this_thread::get_id())
        throw std::runtime_error("Session.render: the session was first rendered from another thread");
      sim::Simulation& sim = session_.simulation();
      if (!renderer_ || renderer_->width() != width || renderer_->height() != height) {
        renderer_.reset();
        renderer_ = std::make_unique<sim::FrameRenderer>(sim.model(), width, height);
        render_thread_ = std::this_thread::get_id();
      }
      renderer_->render(sim.model(), sim.data(), &session_.last_tick().telemetry, "", "", rgb_);
    }
    py::array_t<std::uint8_t> img({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width), py::ssize_t{3}});
    std::memcpy(img.mutable_data(), rgb_.data(), rgb_.size());
    return img;
  }

  sc::Session& session() { return session_; }
  std::mutex& mutex() { return mutex_; }

 private:
  sc::Session session_;
  std::mutex mutex_;
  std::unique_ptr<sim::FrameRenderer> renderer_;
  std::thread::id render_thread_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace

OperatorCommand command_from(py::handle obj) {
  if (py::isinstance<OperatorCommand>(obj)) return obj.cast<OperatorCommand>();
  if (py::isinstance<py::dict>(obj)) {
    const py::object cls = py::module_::import("cmpc._cmpc").attr("Command");
    return cls(**py::reinterpret_borrow<py::dict>(obj)).cast<OperatorCommand>();
  }
  throw py::value_error("command: expected a cmpc.Command, a dict of its fields or None (the scenario's), got " +
                        std::string(py::str(py::type::of(obj).attr("__name__"))));
}

void bind_session(py::module_& m) {
  m.attr("TICK_PERIOD_S") = sim::kTickPeriod_s;
  py::class_<OperatorCommand>(m, "Command",
                              "The operator's command: gait, heading-frame velocity, yaw rate, body height, "
                              "swing height, stance width")
      .def(py::init(&make_command), py::arg("gait") = "stand", py::arg("vx_mps") = 0.0, py::arg("vy_mps") = 0.0,
           py::arg("yaw_rate_radps") = 0.0, py::arg("body_height_m") = 0.45, py::arg("swing_height_m") = 0.10,
           py::arg("stance_width_m") = 0.0)
      .def_property("gait", [](const OperatorCommand& c) { return std::string(gait_name(c.gait)); },
                    [](OperatorCommand& c, const std::string& g) { c.gait = gait_from(g); })
      .def_readwrite("vx_mps", &OperatorCommand::vx_mps)
      .def_readwrite("vy_mps", &OperatorCommand::vy_mps)
      .def_readwrite("yaw_rate_radps", &OperatorCommand::yaw_rate_radps)
      .def_readwrite("body_height_m", &OperatorCommand::body_height_m)
      .def_readwrite("swing_height_m", &OperatorCommand::swing_height_m)
      .def_readwrite("stance_width_m", &OperatorCommand::stance_width_m)
      .def("__repr__", [](const OperatorCommand& c) {
        return "cmpc.Command(gait='" + std::string(gait_name(c.gait)) + "', vx_mps=" + py::repr(py::float_(c.vx_mps)).cast<std::string>() +
               ", vy_mps=" + py::repr(py::float_(c.vy_mps)).cast<std::string>() +
               ", yaw_rate_radps=" + py::repr(py::float_(c.yaw_rate_radps)).cast<std::string>() +
               ", body_height_m=" + py::repr(py::float_(c.body_height_m)).cast<std::string>() +
               ", swing_height_m=" + py::repr(py::float_(c.swing_height_m)).cast<std::string>() +
               ", stance_width_m=" + py::repr(py::float_(c.stance_width_m)).cast<std::string>() + ")";
      })
      .def("__eq__", [](const OperatorCommand& a, const OperatorCommand& b) {
        return a.gait == b.gait && a.vx_mps == b.vx_mps && a.vy_mps == b.vy_mps && a.yaw_rate_radps == b.yaw_rate_radps &&
               a.body_height_m == b.body_height_m && a.swing_height_m == b.swing_height_m &&
               a.stance_width_m == b.stance_width_m;
      });

  py::class_<PySession>(m, "_Session")
      .def(py::init<const sc::Scenario&, double>(), py::arg("scenario"),
           py::arg("stop_after_fall_s") = std::numeric_limits<double>::infinity(),
           py::call_guard<py::gil_scoped_release>())
      .def("reset", &PySession::reset, py::arg("seed") = py::none())
      .def("step", &PySession::step, py::arg("command") = py::none(), py::arg("ticks") = 1)
      .def("sample", &PySession::sample)
      .def("true_state", &PySession::true_state)
      .def("fall", &PySession::fall)
      .def("push", &PySession::push, py::arg("force_world_N"), py::arg("duration_s"))
      .def("render", &PySession::render, py::arg("width") = 640, py::arg("height") = 480)
      .def("scheduled_command", [](PySession& s) {
        std::lock_guard lock(s.mutex());
        return s.session().scheduled_command();
      })
      .def_property_readonly("time_s", [](PySession& s) {
        std::lock_guard lock(s.mutex());
        return s.session().time_s();
      })
      .def_property_readonly("seed", [](PySession& s) { return s.session().seed(); })
      .def_property_readonly("status", [](PySession& s) { return std::string(status_name(s.session().status())); })
      .def_property_readonly("scenario", [](PySession& s) { return s.session().scenario(); })
      .def_property_readonly("nominal_body_height_m",
                             [](PySession& s) { return s.session().robot().nominal_body_height_m; })
      .def_property_readonly("warnings", [](PySession& s) { return s.session().warnings(); });
}

}  // namespace cmpc::python
