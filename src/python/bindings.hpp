#pragma once
// The Python module `cmpc` (docs/python.md): what its three translation units share. The module
// is a thin layer over the C++ API: the scenario session (session.cpp), the controller and the MPC
// alone (controller.cpp), scenario loading, runs and sweeps (module.cpp).
//
// Conventions of every binding: arrays out are float64, C-contiguous and copies (a copy is a few
// dozen doubles; a view into a session would dangle once the session is reset or freed); arrays
// in are float64 (other numeric types are converted) and checked for their shape, with a
// ValueError naming the argument and the expected shape. The GIL is released while the C++ side
// simulates or solves; each object serialises its own calls with a mutex, so two Python threads
// sharing one object do not race.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <string>

#include "cmpc/control/io.hpp"

namespace cmpc::python {

namespace py = pybind11;

/// A float64 array as the bindings take it: forcecast to double, C order.
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A new float64 array of `shape` filled from `data` (row-major).
py::array_t<double> new_array(std::initializer_list<py::ssize_t> shape, const double* data);
/// Eigen column vector / 3x3 matrix (copied row-major) / per-leg 3-vectors as arrays.
py::array_t<double> vec_array(const double* data, py::ssize_t n);
py::array_t<double> mat3_array(const Mat3& m);
py::array_t<double> legs_array(const std::array<Vec3, kNumLegs>& v);
py::array_t<double> flags_array(const std::array<bool, kNumLegs>& flags);

/// `a` as a float64 array of exactly `shape`; ValueError "<what>: expected ..." otherwise.
InArray checked_array(py::handle a, std::initializer_list<py::ssize_t> shape, const std::string& what);

/// An OperatorCommand from a cmpc.Command or a dict of its fields (ValueError on bad ones).
OperatorCommand command_from(py::handle obj);
/// A BodyState as a dict of arrays (p_world_m, v_world_mps, rpy_rad, omega_world_radps, R_body_to_world).
py::dict body_state_dict(const BodyState& b);
/// The controller's telemetry as a dict (docs/python.md "Telemetry").
py::dict telemetry_dict(const ControllerTelemetry& t);

/// The 36-vector layout of sensor readings (docs/python.md "Sensors").
inline constexpr int kSensorSize = 36;
void sensors_to_array(const SensorReadings& s, double* out);
SensorReadings sensors_from_array(const double* in);

void bind_session(py::module_& m);
void bind_controller(py::module_& m);

}  // namespace cmpc::python
