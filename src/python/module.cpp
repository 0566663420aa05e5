// The module's entry point (PYBIND11_MODULE _cmpc): error translation, the array and dict helpers
// of bindings.hpp, scenario loading, run() and sweep(). The package's Python part
// (python/cmpc/__init__.py) re-exports these and adds dict scenarios and the environment.
#include <pybind11/stl.h>

#include <cstring>
#include <mutex>
#include <stdexcept>

#include "cmpc/config/scenario_file.hpp"
#include "cmpc/config/yaml_error.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/scenario/run_outputs.hpp"
#include "cmpc/scenario/runner.hpp"
#include "cmpc/scenario/sweep.hpp"
#include "cmpc/sim/mujoco_model.hpp"
#include "cmpc/sim/render.hpp"
#include "python/bindings.hpp"

namespace cmpc::python {

namespace sc = cmpc::scenario;

py::array_t<double> new_array(std::initializer_list<py::ssize_t> shape, const double* data) {
  py::array_t<double> a{std::vector<py::ssize_t>(shape)};
  std::memcpy(a.mutable_data(), data, static_cast<std::size_t>(a.size()) * sizeof(double));
  return a;
}

py::array_t<double> vec_array(const double* data, py::ssize_t n) { return new_array({n}, data); }

py::array_t<double> mat3_array(const Mat3& m) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = m;
  return new_array({3, 3}, r.data());
}

py::array_t<double> legs_array(const std::array<Vec3, kNumLegs>& v) {
  double d[kNumLegs * 3];
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i) d[3 * leg + i] = v[leg][i];
  return new_array({kNumLegs, 3}, d);
}

py::array_t<double> flags_array(const std::array<bool, kNumLegs>& flags) {
  double d[kNumLegs];
  for (int leg = 0; leg < kNumLegs; ++leg) d[leg] = flags[leg] ? 1.0 : 0.0;
  return new_array({kNumLegs}, d);
}

namespace {

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

}  // namespace

InArray checked_array(py::handle a, std::initializer_list<py::ssize_t> shape, const std::string& what) {
  const std::vector<py::ssize_t> want(shape);
  InArray arr;
  try {
    arr = InArray::ensure(a);
  } catch (const py::error_already_set&) {
    arr = InArray();
  }
  if (!arr) {
    PyErr_Clear();
    throw py::value_error(what + ": expected a float64 array of shape " + shape_text(want) + ", got " +
                          std::string(py::str(py::type::of(a).attr("__name__"))));
  }
  std::vector<py::ssize_t> got(arr.shape(), arr.shape() + arr.ndim());
  if (got != want)
    throw py::value_error(what + ": expected a float64 array of shape " + shape_text(want) + ", got shape " +
                          shape_text(got));
  return arr;
}

py::dict body_state_dict(const BodyState& b) {
  py::dict d;
  d["p_world_m"] = vec_array(b.p_world_m.data(), 3);
  d["v_world_mps"] = vec_array(b.v_world_mps.data(), 3);
  d["rpy_rad"] = vec_array(b.rpy_rad.data(), 3);
  d["omega_world_radps"] = vec_array(b.omega_world_radps.data(), 3);
  d["R_body_to_world"] = mat3_array(b.R_body_to_world);
  return d;
}

py::dict telemetry_dict(const ControllerTelemetry& t) {
  py::dict d;
  d["gait"] = std::string(gait_name(t.gait));
  d["contact_scheduled"] = flags_array(t.contact_scheduled);
  d["touchdown_detected"] = flags_array(t.touchdown_detected);
  d["f_world_N"] = legs_array(t.f_world_N);
  d["foothold_world_m"] = legs_array(t.foothold_world_m);
  d["estimate"] = body_state_dict(t.estimate);
  d["mpc_solved_this_tick"] = t.mpc_solved_this_tick;
  d["mpc_solve_us"] = t.mpc_solve_us;
  d["mpc_status"] = std::string(mpc_status_name(t.mpc_status));
  d["mpc_qp_status"] = std::string(qp_status_name(t.mpc_qp_status));
  d["mpc_fault"] = t.mpc_fault;
  d["mpc_consecutive_faults"] = t.mpc_consecutive_faults;
  d["mpc_overruns"] = t.mpc_overruns;
  d["mpc_qp_failures"] = t.mpc_qp_failures;
  d["guard_flags"] = t.guard_flags;
  d["guard_gait"] = std::string(gait_name(t.guard_gait));
  d["guard_vx_mps"] = t.guard_vx_mps;
  d["guard_vy_mps"] = t.guard_vy_mps;
  d["guard_yaw_rate_radps"] = t.guard_yaw_rate_radps;
  d["capture_margin_m"] = t.capture_margin_m;
  d["friction_mu"] = t.friction_mu;
  d["friction_slips"] = t.friction_slips;
  d["standing_up"] = t.standing_up;
  d["safe_mode"] = t.safe_mode;
  const SafetyCounters& s = t.safety;
  py::dict safety;
  safety["nonfinite_ticks"] = s.nonfinite_ticks;
  safety["out_of_range_ticks"] = s.out_of_range_ticks;
  safety["imu_lost_ticks"] = s.imu_lost_ticks;
  safety["held_ticks"] = s.held_ticks;
  safety["rejected_ticks"] = s.rejected_ticks;
  safety["stale_ticks"] = s.stale_ticks;
  safety["torque_nonfinite"] = s.torque_nonfinite;
  safety["torque_clamped"] = s.torque_clamped;
  safety["safe_mode_reason"] = s.safe_mode_reason;
  d["safety"] = safety;
  return d;
}

// [t_s, q_rad(12), dq_radps(12), imu_quat_wxyz(4), gyro_body_radps(3), accel_body_mps2(3), imu_valid]
void sensors_to_array(const SensorReadings& s, double* o) {
  o[0] = s.t_s;
  for (int i = 0; i < kNumJoints; ++i) o[1 + i] = s.q_rad[i];
  for (int i = 0; i < kNumJoints; ++i) o[13 + i] = s.dq_radps[i];
  o[25] = s.imu_quat_body_to_world.w();
  o[26] = s.imu_quat_body_to_world.x();
  o[27] = s.imu_quat_body_to_world.y();
  o[28] = s.imu_quat_body_to_world.z();
  for (int i = 0; i < 3; ++i) o[29 + i] = s.gyro_body_radps[i];
  for (int i = 0; i < 3; ++i) o[32 + i] = s.accel_body_mps2[i];
  o[35] = s.imu_valid ? 1.0 : 0.0;
}

SensorReadings sensors_from_array(const double* in) {
  SensorReadings s;
  s.t_s = in[0];
  for (int i = 0; i < kNumJoints; ++i) s.q_rad[i] = in[1 + i];
  for (int i = 0; i < kNumJoints; ++i) s.dq_radps[i] = in[13 + i];
  s.imu_quat_body_to_world = Quat(in[25], in[26], in[27], in[28]);
  for (int i = 0; i < 3; ++i) s.gyro_body_radps[i] = in[29 + i];
  for (int i = 0; i < 3; ++i) s.accel_body_mps2[i] = in[32 + i];
  s.imu_valid = in[35] != 0.0;
  return s;
}

namespace {

py::object json_to_python(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::dict record_dict(const sc::RunRecord& r) {
  py::dict d;
  const sc::Variant& v = r.variant;
  d["index"] = v.index;
  d["seed"] = v.seed;
  d["push"] = v.push;
  d["push_t_s"] = v.push_t_s;
  d["push_impulse_Ns"] = v.push_impulse_Ns;
  d["push_direction"] = v.push_direction;
  d["push_force_body_N"] = vec_array(v.push_force_body_N.data(), 3);
  d["friction"] = v.friction ? py::object(py::float_(*v.friction)) : py::object(py::none());
  d["payload_kg"] = v.payload_kg ? py::object(py::float_(*v.payload_kg)) : py::object(py::none());
  d["terrain_seed"] = v.terrain_seed ? py::object(py::int_(*v.terrain_seed)) : py::object(py::none());
  d["survived"] = r.survived;
  d["completed"] = r.completed;
  d["fell"] = r.fell;
  d["diverged"] = r.diverged;
  d["safe_mode"] = r.safe_mode;
  d["expect_passed"] = r.expect_passed;
  d["error"] = r.error;
  d["fall_time_s"] = r.fall_time_s;
  d["fall_reason"] = r.fall_reason;
  d["max_abs_roll_deg"] = r.max_abs_roll_deg;
  d["max_abs_pitch_deg"] = r.max_abs_pitch_deg;
  d["mpc_failures"] = r.mpc_failures;
  d["mpc_qp_failures"] = r.mpc_qp_failures;
  d["mpc_overruns"] = r.mpc_overruns;
  d["wall_time_s"] = r.wall_time_s;
  // --vary operator: the tags, the program's timeline and the last event before a fall
  auto event_dict = [](const sc::OperatorEvent& e) {
    py::dict x;
    x["t_s"] = e.t_s;
    x["type"] = std::string(sc::operator_event_name(e.type));
    x["gait"] = std::string(cmpc::gait_name(e.gait));
    x["from_gait"] = std::string(cmpc::gait_name(e.from_gait));
    x["size"] = e.size;
    x["direction_deg"] = e.direction_deg;
    return x;
  };
  auto names = [](std::uint32_t bits, auto name_of, int n) {
    py::list out;
    for (int i = 0; i < n; ++i)
      if (bits >> i & 1u) out.append(std::string(name_of(i)));
    return out;
  };
  if (v.op) {
    d["duration_s"] = v.op->duration_s;
    d["terrain_class"] = std::string(sc::terrain_class_name(v.op->terrain));
    d["gaits"] = names(v.op->gaits, [](int i) { return cmpc::kGaitNames[i]; }, cmpc::kNumGaits);
    d["events"] = names(v.op->events, [](int i) { return sc::operator_event_name(static_cast<sc::OperatorEventType>(i)); },
                        sc::kNumOperatorEventTypes);
    d["pushes"] = v.op->pushes;
  }
  if (v.program) {
    py::list timeline;
    for (const sc::OperatorEvent& e : v.program->timeline) timeline.append(event_dict(e));
    d["timeline"] = timeline;
  }
  d["fall_event"] = r.fall_event ? py::object(event_dict(*r.fall_event)) : py::object(py::none());
  d["fall_event_before_s"] = r.fall_event ? py::object(py::float_(r.fall_event_before_s)) : py::object(py::none());
  return d;
}

py::dict run(const sc::Scenario& scenario, std::optional<std::uint64_t> seed, const std::string& out_dir,
             double log_hz) {
  if (!(log_hz > 0.0 && log_hz <= 1000.0)) throw py::value_error("run: log_hz: expected a number in (0, 1000]");
  sc::RunOptions opt;
  opt.seed = seed;
  opt.log_hz = log_hz;
  opt.record_log = !out_dir.empty();
  sc::RunResult r;
  {
    py::gil_scoped_release release;
    r = sc::run_scenario(scenario, opt);
    if (!out_dir.empty()) sc::write_run_outputs(r, out_dir);
  }
  py::dict d = json_to_python(sc::summary_json(r.metrics));
  d["mpc_solve_us_all"] = vec_array(r.metrics.mpc.solve_us.data(), static_cast<py::ssize_t>(r.metrics.mpc.solve_us.size()));
  return d;
}

py::list sweep(const sc::Scenario& scenario, int runs, const std::string& vary, std::optional<std::uint64_t> seed,
               int jobs, double push_speed_mps, std::optional<std::array<double, 2>> push_window_s,
               std::optional<int> first, std::optional<int> last, std::optional<std::vector<std::string>> operator_terrain) {
  const auto flags = sc::parse_vary(vary);
  if (!flags)
    throw py::value_error("sweep: vary '" + vary +
                          "': expected push, friction, payload, terrain_seed, noise, all or operator (comma-separated)");
  if (const std::string why = sc::vary_conflict(*flags); !why.empty())
    throw py::value_error("sweep: vary '" + vary + "': " + why);
  if (runs < 1) throw py::value_error("sweep: runs: expected an integer >= 1");
  if (jobs < 1) throw py::value_error("sweep: jobs: expected an integer >= 1");
  sc::SweepSpec spec;
  spec.vary = *flags;
  spec.runs = runs;
  spec.seed = seed.value_or(scenario.seed);
  spec.push_speed_mps = push_speed_mps;
  if (push_window_s) {
    if ((*push_window_s)[0] < 0 || (*push_window_s)[0] > (*push_window_s)[1])
      throw py::value_error("sweep: push_window_s: expected (FROM, TO) with 0 <= FROM <= TO");
    spec.push_window_s = *push_window_s;
  }
  if (operator_terrain) {
    if (!(spec.vary & sc::kVaryOperator)) throw py::value_error("sweep: operator_terrain: only with vary='operator'");
    std::array<double, sc::kNumTerrainClasses> w{};
    for (const std::string& name : *operator_terrain) {
      sc::TerrainClass c;
      if (!sc::parse_terrain_class(name, c))
        throw py::value_error("sweep: operator_terrain: '" + name + "': expected flat, low_friction, slope, rough or debris");
      w[static_cast<int>(c)] = spec.operator_spec.terrain_weights[static_cast<int>(c)];
    }
    if (operator_terrain->empty()) throw py::value_error("sweep: operator_terrain: expected at least one class");
    spec.operator_spec.terrain_weights = w;
  }
  const int lo = first.value_or(0), hi = last.value_or(runs);
  if (lo < 0 || hi > runs || lo > hi) throw py::value_error("sweep: expected 0 <= first <= last <= runs");
  sc::SweepOptions opt;
  opt.jobs = jobs;
  std::vector<sc::RunRecord> records;
  {
    py::gil_scoped_release release;
    records = sc::run_sweep(scenario, spec, lo, hi, opt);
  }
  py::list out;
  for (const auto& r : records) out.append(record_dict(r));
  return out;
}

}  // namespace

}  // namespace cmpc::python

PYBIND11_MODULE(_cmpc, m) {
  namespace py = pybind11;
  namespace sc = cmpc::scenario;
  using namespace cmpc::python;
  m.doc() = "Convex MPC locomotion (MIT Cheetah 3) in MuJoCo: the C++ core of the cmpc package";

  // Bad input is a ValueError with the command line's message (file, line, field, expected form).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cmpc::YamlError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const cmpc::ControllerConfigError& e) {
      PyErr_SetString(PyExc_ValueError, (std::string("controller override `") + e.key() + "`: " + e.what()).c_str());
    } catch (const sc::RunOutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const cmpc::sim::MujocoError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const cmpc::sim::RenderError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<sc::Scenario>(m, "Scenario", "A loaded, validated scenario (load_scenario)")
      .def_readonly("file", &sc::Scenario::file)
      .def_readonly("name", &sc::Scenario::name)
      .def_readonly("description", &sc::Scenario::description)
      .def_readonly("robot_path", &sc::Scenario::robot_path)
      .def_readonly("duration_s", &sc::Scenario::duration_s)
      .def_readonly("seed", &sc::Scenario::seed)
      .def_property_readonly("estimator", [](const sc::Scenario& s) { return std::string(cmpc::estimator_name(s.estimator)); })
      .def_readonly("controller_overrides", &sc::Scenario::controller_overrides)
      .def("__repr__", [](const sc::Scenario& s) { return "<cmpc.Scenario " + s.name + " from " + s.file + ">"; });

  m.def("_load_scenario_file", &sc::load_scenario, py::arg("path"), py::arg("overrides") = std::vector<std::string>{});
  m.def("_load_scenario_text", &sc::load_scenario_text, py::arg("text"), py::arg("file"),
        py::arg("overrides") = std::vector<std::string>{});
  m.def("repo_root", &sc::repo_root, "The folder robots/ and config/ are read from ($CMPC_ROOT or the source tree)");
  m.def("scenario_keys", [] {
    py::list out;
    for (const auto& f : sc::scenario_field_docs()) {
      py::dict d;
      d["key"] = f.key;
      d["expected"] = f.form;
      d["unit"] = f.unit;
      d["doc"] = f.doc;
      out.append(d);
    }
    return out;
  }, "Every scenario key with its expected form, unit and doc (as `cmpc config --scenario`)");
  m.def("_run", &run, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("out_dir") = "",
        py::arg("log_hz") = 1000.0);
  m.def("_sweep", &sweep, py::arg("scenario"), py::arg("runs") = 10, py::arg("vary") = "push",
        py::arg("seed") = py::none(), py::arg("jobs") = 1, py::arg("push_speed_mps") = 1.2,
        py::arg("push_window_s") = py::none(), py::arg("first") = py::none(), py::arg("last") = py::none(),
        py::arg("operator_terrain") = py::none());
  m.attr("SENSOR_SIZE") = kSensorSize;
  py::list gaits;
  for (auto g : cmpc::kGaitNames) gaits.append(std::string(g));
  m.attr("GAITS") = py::tuple(gaits);

  bind_session(m);
  bind_controller(m);
}
