#include "cmpc/mpc/mpc_params.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "cmpc/robot/yaml_fields.hpp"

namespace cmpc {

const char* qp_solver_name(QpSolverKind kind) {
  switch (kind) {
    case QpSolverKind::kLeastDistance: return "least_distance";
    case QpSolverKind::kDualActiveSet: return "active_set";
    case QpSolverKind::kInteriorPoint: return "ipm";
  }
  return "unknown";
}

bool parse_qp_solver_name(std::string_view name, QpSolverKind* kind) {
  for (QpSolverKind k : {QpSolverKind::kLeastDistance, QpSolverKind::kDualActiveSet, QpSolverKind::kInteriorPoint}) {
    if (name == qp_solver_name(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}


namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("invalid MPC parameter: " + what);
}

double read_double(const YAML::Node& node, const std::string& where) {
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": expected a number");
  }
}

template <int N>
Eigen::Matrix<double, N, 1> read_vec(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() != N)
    throw std::invalid_argument(where + ": expected a list of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = read_double(node[i], where + "[" + std::to_string(i) + "]");
  return v;
}

}  // namespace

MpcParams default_mpc_params() {
  MpcParams p;
  p.weights.segment<3>(kTheta) << 1.0, 1.0, 1.0;
  p.weights.segment<3>(kPos) << 0.0, 0.0, 50.0;
  p.weights.segment<3>(kOmega) << 0.0, 0.0, 1.0;
  p.weights.segment<3>(kVel) << 1.0, 1.0, 1.0;
  return p;
}

void validate(const MpcParams& p) {
  require(std::isfinite(p.body.mass_kg) && p.body.mass_kg > 0, "mass_kg must be > 0");
  require(p.body.inertia_body_kgm2.allFinite(), "inertia_body_kgm2 must be finite");
  require(p.body.inertia_body_kgm2.isApprox(p.body.inertia_body_kgm2.transpose()),
          "inertia_body_kgm2 must be symmetric");
  require(Eigen::SelfAdjointEigenSolver<Mat3>(p.body.inertia_body_kgm2).eigenvalues().minCoeff() > 0,
          "inertia_body_kgm2 must be positive definite");
  require(std::isfinite(p.gravity_mps2) && p.gravity_mps2 > 0, "gravity_mps2 must be > 0");
  require(std::isfinite(p.mu) && p.mu > 0, "mu must be > 0");
  require(std::isfinite(p.f_min_N) && p.f_min_N >= 0, "f_min_N must be >= 0");
  require(std::isfinite(p.f_max_N) && p.f_max_N >= p.f_min_N, "f_max_N must be >= f_min_N");
  require(std::isfinite(p.alpha) && p.alpha > 0, "alpha must be > 0 (the QP must be strictly convex)");
  require(p.weights.allFinite() && p.weights.minCoeff() >= 0, "weights must be finite and >= 0");
  require(p.weights[kGravity] == 0, "the gravity state cannot be weighted");
  require(p.horizon >= 1 && p.horizon <= kMaxHorizon,
          "horizon must be in [1, " + std::to_string(kMaxHorizon) + "]");
  require(std::isfinite(p.dt_s) && p.dt_s > 0 && p.dt_s <= 0.2, "dt_s must be in (0, 0.2]");
  require(p.qp_max_iterations >= 1, "qp_max_iterations must be >= 1");
}

MpcParams mpc_params_from_yaml(const YAML::Node& node, const std::string& source) {
  const std::string at = source + ": mpc.";
  if (!node.IsMap()) throw std::invalid_argument(source + ": mpc: expected a map of MPC parameters");
  static const std::set<std::string> known = {"mass_kg", "inertia_body_kgm2", "gravity_mps2", "mu",
                                              "f_min_N", "f_max_N", "alpha", "weights", "horizon",
                                              "dt_s", "qp_max_iterations", "solver", "warm_start"};
  for (const auto& kv : node) {
    const std::string key = yaml_key_or_invalid(kv.first, source + ": mpc", "an MPC parameter name");
    if (!known.count(key)) throw std::invalid_argument(at + key + ": unknown key");
  }
  MpcParams p = default_mpc_params();
  if (node["mass_kg"]) p.body.mass_kg = read_double(node["mass_kg"], at + "mass_kg");
  if (node["inertia_body_kgm2"])
    p.body.inertia_body_kgm2 = read_vec<3>(node["inertia_body_kgm2"], at + "inertia_body_kgm2").asDiagonal();
  if (node["gravity_mps2"]) p.gravity_mps2 = read_double(node["gravity_mps2"], at + "gravity_mps2");
  if (node["mu"]) p.mu = read_double(node["mu"], at + "mu");
  if (node["f_min_N"]) p.f_min_N = read_double(node["f_min_N"], at + "f_min_N");
  if (node["f_max_N"]) p.f_max_N = read_double(node["f_max_N"], at + "f_max_N");
  if (node["alpha"]) p.alpha = read_double(node["alpha"], at + "alpha");
  if (node["dt_s"]) p.dt_s = read_double(node["dt_s"], at + "dt_s");
  if (node["horizon"]) {
    const double h = read_double(node["horizon"], at + "horizon");
    if (h != std::floor(h)) throw std::invalid_argument(at + "horizon: expected an integer");
    p.horizon = static_cast<int>(h);
  }
  if (node["qp_max_iterations"]) {
    const double it = read_double(node["qp_max_iterations"], at + "qp_max_iterations");
    if (it != std::floor(it)) throw std::invalid_argument(at + "qp_max_iterations: expected an integer");
    p.qp_max_iterations = static_cast<int>(it);
  }
  if (node["solver"]) {
    if (!node["solver"].IsScalar())
      throw std::invalid_argument(at + "solver: expected " + kQpSolverNames + ", got " + yaml_flow(node["solver"]));
    const std::string s = node["solver"].Scalar();
    if (!parse_qp_solver_name(s, &p.solver))
      throw std::invalid_argument(at + "solver: expected " + kQpSolverNames + ", got '" + s + "'");
  }
  if (node["warm_start"]) {
    try {
      p.warm_start = node["warm_start"].as<bool>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(at + "warm_start: expected true or false");
    }
  }
  if (const YAML::Node w = node["weights"]) {
    if (!w.IsMap()) throw std::invalid_argument(at + "weights: expected a map with theta, p, omega, v");
    for (const auto& kv : w) {
      const std::string key = yaml_key_or_invalid(kv.first, at + "weights", "theta, p, omega or v");
      const int offset = key == "theta" ? kTheta : key == "p" ? kPos : key == "omega" ? kOmega : key == "v" ? kVel : -1;
      if (offset < 0) throw std::invalid_argument(at + "weights." + key + ": unknown key (expected theta, p, omega, v)");
      p.weights.segment<3>(offset) = read_vec<3>(kv.second, at + "weights." + key);
    }
  }
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return p;
}

}  // namespace cmpc
