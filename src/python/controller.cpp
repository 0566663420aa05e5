// cmpc.Controller (the controller alone: control/controller_factory.hpp, for another simulator or a
// robot) and cmpc.Mpc (the convex MPC alone: mpc/convex_mpc.hpp), with the bench cases' MPC inputs
// (bench/cases/*.yaml, as `cmpc qp dump` poses them).
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "app/mpc_cases.hpp"
#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/control/controller_factory.hpp"
#include "cmpc/math/rotation.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "python/bindings.hpp"

namespace cmpc::python {

namespace {

/// robots/<name>.yaml of the repository, or a path ending in .yaml.
std::string robot_path(const std::string& robot) {
  const bool is_path = robot.size() > 5 && robot.substr(robot.size() - 5) == ".yaml";
  return is_path ? robot : scenario::repo_root() + "/robots/" + robot + ".yaml";
}

std::string config_dir_or_default(const std::string& dir) {
  return dir.empty() ? scenario::repo_root() + "/config" : dir;
}

/// The controller for one robot, ticked from Python.
class PyController {
 public:
  PyController(const std::string& robot, const std::map<std::string, std::string>& overrides,
               const std::string& estimator, double tick_period_s, bool starts_lying, const std::string& config_dir)
      : robot_(load_robot_model(robot_path(robot))) {
    const auto e = parse_estimator(estimator);
    if (!e) throw py::value_error("Controller: estimator '" + estimator + "': expected kalman or ground_truth");
    if (!(tick_period_s > 0.0)) throw py::value_error("Controller: tick_period_s: expected a number > 0");
    ControllerSetup setup;
    setup.robot = &robot_;
    setup.config_dir = config_dir_or_default(config_dir);
    setup.overrides = overrides;
    setup.estimator = *e;
    setup.tick_period_s = tick_period_s;
    setup.starts_lying = starts_lying;
    estimator_ = *e;
    controller_ = make_controller(setup);
  }

  py::array_t<double> tick(py::handle sensors, py::handle command, py::handle ground_truth) {
    const InArray s = checked_array(sensors, {kSensorSize}, "Controller.tick: sensors");
    const SensorReadings readings = sensors_from_array(s.data());
    const OperatorCommand c = command_from(command);
    const bool need_truth = estimator_ == EstimatorChoice::kGroundTruth;
    if (need_truth == ground_truth.is_none())
      throw py::value_error(need_truth ? "Controller.tick: ground_truth: expected a 13-vector (the estimator is ground_truth)"
                                       : "Controller.tick: ground_truth: only for estimator='ground_truth'");
    BodyState truth;
    if (need_truth) {
      // [p_world_m(3), quat_body_to_world wxyz(4), v_world_mps(3), omega_world_radps(3)]
      const InArray g = checked_array(ground_truth, {13}, "Controller.tick: ground_truth");
      const double* x = g.data();
      truth.p_world_m = Vec3(x[0], x[1], x[2]);
      truth.R_body_to_world = Quat(x[3], x[4], x[5], x[6]).normalized().toRotationMatrix();
      truth.rpy_rad = rpy_from_rotation(truth.R_body_to_world);
      truth.v_world_mps = Vec3(x[7], x[8], x[9]);
      truth.omega_world_radps = Vec3(x[10], x[11], x[12]);
    }
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      controller_->tick(readings, need_truth ? &truth : nullptr, c, torques_, telemetry_);
    }
    return vec_array(torques_.tau_Nm.data(), kNumJoints);
  }

  py::dict telemetry() {
    std::lock_guard lock(mutex_);
    return telemetry_dict(telemetry_);
  }

  const RobotModel& robot() const { return robot_; }

 private:
  RobotModel robot_;
  EstimatorChoice estimator_ = EstimatorChoice::kKalman;
  std::unique_ptr<Controller> controller_;
  JointTorques torques_;
  ControllerTelemetry telemetry_;
  std::mutex mutex_;
};

MpcParams mpc_params(std::optional<int> horizon, std::optional<double> dt_s, const std::string& gait,
                     const std::map<std::string, std::string>& overrides, const std::string& config_dir,
                     const std::string& robot) {
  const ControllerConfig config =
      load_controller_config(config_dir_or_default(config_dir), load_robot_model(robot_path(robot)), overrides);
  const auto g = parse_gait(gait);
  if (!g) throw py::value_error("Mpc: gait '" + gait + "': expected one of the cmpc.GAITS");
  const GaitParams& timing = config.gaits[static_cast<int>(*g)];
  MpcParams p = config.mpc;
  // a horizon given here spans one cycle; mpc.horizon_steps (an override) keeps the gait's step
  p.horizon = horizon.value_or(mpc_horizon_steps(p, timing));
  p.dt_s = dt_s.value_or(horizon ? timing.period_s / p.horizon : timing.mpc_dt_s());
  return p;  // validated by ConvexMpc's constructor (std::invalid_argument: ValueError)
}

py::dict params_dict(const MpcParams& p) {
  py::dict d;
  d["mass_kg"] = p.body.mass_kg;
  d["inertia_body_kgm2"] = mat3_array(p.body.inertia_body_kgm2);
  d["gravity_mps2"] = p.gravity_mps2;
  d["mu"] = p.mu;
  d["f_min_N"] = p.f_min_N;
  d["f_max_N"] = p.f_max_N;
  d["alpha"] = p.alpha;
  d["weights"] = vec_array(p.weights.data(), kStateDim);
  d["horizon"] = p.horizon;
  d["dt_s"] = p.dt_s;
  d["solver"] = std::string(qp_solver_name(p.solver));
  d["structure"] = std::string(qp_structure_name(p.structure));
  d["qp_max_iterations"] = p.qp_max_iterations;
  d["warm_start"] = p.warm_start;
  return d;
}

/// The MPC, solved from Python.
class PyMpc {
 public:
  explicit PyMpc(const MpcParams& params) : mpc_(params) {}

  py::dict solve(py::handle x0, py::handle reference, py::handle contacts, py::handle feet, int shift) {
    const int k = mpc_.params().horizon;
    const InArray a = checked_array(x0, {kStateDim}, "Mpc.solve: x0");
    const InArray r = checked_array(reference, {k, kStateDim}, "Mpc.solve: reference (horizon x 13)");
    const InArray c = checked_array(contacts, {k, kNumLegs}, "Mpc.solve: contacts (horizon x 4)");
    const InArray f = checked_array(feet, {k, kNumLegs, 3}, "Mpc.solve: feet (horizon x 4 x 3)");
    if (shift < 0) throw py::value_error("Mpc.solve: warm_start_shift_steps: expected an integer >= 0");
    input_.x0 = Eigen::Map<const StateVec>(a.data());
    for (int n = 0; n < kMaxHorizon; ++n) {
      const bool in = n < k;
      input_.x_ref[n] = in ? StateVec(Eigen::Map<const StateVec>(r.data() + n * kStateDim)) : StateVec::Zero();
      for (int leg = 0; leg < kNumLegs; ++leg) {
        input_.contacts[n][leg] = in && c.data()[n * kNumLegs + leg] != 0.0;
        input_.r_world_m[n][leg] = in ? Vec3(Eigen::Map<const Vec3>(f.data() + (n * kNumLegs + leg) * 3)) : Vec3::Zero();
      }
    }
    input_.warm_start_shift_steps = shift;
    const MpcOutput* out = nullptr;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      out = &mpc_.update(input_);
    }
    return output_dict(*out);
  }

  void reset_warm_start() {
    std::lock_guard lock(mutex_);
    mpc_.reset_warm_start();
  }

  const MpcParams& params() const { return mpc_.params(); }

 private:
  py::dict output_dict(const MpcOutput& o) const {
    const int k = mpc_.params().horizon;
    py::dict d;
    d["f_world_N"] = legs_array(o.f_world_N);
    py::array_t<double> forces({k, kNumLegs, 3});
    py::array_t<double> states({k, kStateDim});
    double* fp = forces.mutable_data();
    double* sp = states.mutable_data();
    for (int n = 0; n < k; ++n) {
      for (int leg = 0; leg < kNumLegs; ++leg)
        for (int i = 0; i < 3; ++i) fp[(n * kNumLegs + leg) * 3 + i] = o.forces_world_N[n][leg][i];
      for (int i = 0; i < kStateDim; ++i) sp[n * kStateDim + i] = o.states[n][i];
    }
    d["forces_world_N"] = forces;
    d["states"] = states;
    const MpcSolveInfo& i = o.info;
    d["status"] = std::string(mpc_status_name(i.status));
    d["qp_status"] = std::string(qp_status_name(i.qp_status));
    d["variables"] = i.variables;
    d["constraints"] = i.constraints;
    d["active_constraints"] = i.active_constraints;
    d["iterations"] = i.iterations;
    d["stagewise"] = i.stagewise;
    d["build_us"] = i.build_us;
    d["solve_us"] = i.solve_us;
    d["total_us"] = i.total_us;
    d["stationarity"] = i.stationarity;
    d["primal_infeasibility"] = i.primal_infeasibility;
    d["objective"] = i.objective;
    return d;
  }

  ConvexMpc mpc_;
  MpcInput input_;
  std::mutex mutex_;
};

py::dict mpc_case(const std::string& name, int horizon) {
  const app::MpcCase c = app::load_mpc_case(name, horizon);
  const int k = c.params.horizon;
  py::dict d;
  d["name"] = c.name;
  d["horizon"] = k;
  d["dt_s"] = c.params.dt_s;
  d["x0"] = vec_array(c.input.x0.data(), kStateDim);
  py::array_t<double> ref({k, kStateDim}), contacts({k, kNumLegs}), feet({k, kNumLegs, 3});
  for (int n = 0; n < k; ++n) {
    for (int i = 0; i < kStateDim; ++i) ref.mutable_data()[n * kStateDim + i] = c.input.x_ref[n][i];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      contacts.mutable_data()[n * kNumLegs + leg] = c.input.contacts[n][leg] ? 1.0 : 0.0;
      for (int i = 0; i < 3; ++i) feet.mutable_data()[(n * kNumLegs + leg) * 3 + i] = c.input.r_world_m[n][leg][i];
    }
  }
  d["reference"] = ref;
  d["contacts"] = contacts;
  d["feet"] = feet;
  d["warm_start_shift_steps"] = c.input.warm_start_shift_steps;
  return d;
}

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PyController>(m, "_Controller")
      .def(py::init<const std::string&, const std::map<std::string, std::string>&, const std::string&, double, bool,
                    const std::string&>(),
           py::arg("robot") = "cheetah3", py::arg("overrides") = std::map<std::string, std::string>{},
           py::arg("estimator") = "kalman", py::arg("tick_period_s") = 0.001, py::arg("starts_lying") = true,
           py::arg("config_dir") = "")
      .def("tick", &PyController::tick, py::arg("sensors"), py::arg("command"), py::arg("ground_truth") = py::none())
      .def("telemetry", &PyController::telemetry)
      .def_property_readonly("nominal_body_height_m", [](const PyController& c) { return c.robot().nominal_body_height_m; })
      .def_property_readonly("total_mass_kg", [](const PyController& c) { return c.robot().total_mass_kg(); });

  py::class_<PyMpc>(m, "_Mpc")
      .def(py::init([](std::optional<int> horizon, std::optional<double> dt_s, const std::string& gait,
                       const std::map<std::string, std::string>& overrides, const std::string& config_dir,
                       const std::string& robot) {
             return std::make_unique<PyMpc>(mpc_params(horizon, dt_s, gait, overrides, config_dir, robot));
           }),
           py::arg("horizon") = py::none(), py::arg("dt_s") = py::none(), py::arg("gait") = "trot",
           py::arg("overrides") = std::map<std::string, std::string>{}, py::arg("config_dir") = "",
           py::arg("robot") = "cheetah3")
      .def("solve", &PyMpc::solve, py::arg("x0"), py::arg("reference"), py::arg("contacts"), py::arg("feet"),
           py::arg("warm_start_shift_steps") = 1)
      .def("reset_warm_start", &PyMpc::reset_warm_start)
      .def_property_readonly("params", [](const PyMpc& p) { return params_dict(p.params()); })
      .def_property_readonly("horizon", [](const PyMpc& p) { return p.params().horizon; })
      .def_property_readonly("dt_s", [](const PyMpc& p) { return p.params().dt_s; });

  m.def("make_state",
        [](py::handle rpy, py::handle p, py::handle omega, py::handle v, double gravity_mps2) {
          const InArray a = checked_array(rpy, {3}, "make_state: rpy_rad");
          const InArray b = checked_array(p, {3}, "make_state: p_world_m");
          const InArray c = checked_array(omega, {3}, "make_state: omega_world_radps");
          const InArray d = checked_array(v, {3}, "make_state: v_world_mps");
          const StateVec x = make_srbd_state(Eigen::Map<const Vec3>(a.data()), Eigen::Map<const Vec3>(b.data()),
                                             Eigen::Map<const Vec3>(c.data()), Eigen::Map<const Vec3>(d.data()),
                                             gravity_mps2);
          return vec_array(x.data(), kStateDim);
        },
        py::arg("rpy_rad"), py::arg("p_world_m"), py::arg("omega_world_radps"), py::arg("v_world_mps"),
        py::arg("gravity_mps2") = 9.8,
        "The MPC's 13-state [rpy_rad, p_world_m, omega_world_radps, v_world_mps, -gravity_mps2] (eq. 17)");
  m.def("mpc_case", &mpc_case, py::arg("name"), py::arg("horizon") = 0,
        "The MPC input of a bench case (bench/cases/<name>.yaml or a path), as `cmpc qp dump` poses it");
}

}  // namespace cmpc::python
