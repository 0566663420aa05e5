#include "cmpc/mpc/mpc_params.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace cmpc {

namespace {

/// The value of `all` whose name_of is `name` into *out (unchanged, false, for any other name).
template <class E, std::size_t N>
bool parse_name(std::string_view name, const E (&all)[N], const char* (*name_of)(E), E* out) {
  for (E e : all) {
    if (name == name_of(e)) {
      *out = e;
      return true;
    }
  }
  return false;
}

}  // namespace

const char* qp_solver_name(QpSolverKind kind) {
  switch (kind) {
    case QpSolverKind::kLeastDistance: return "least_distance";
    case QpSolverKind::kDualActiveSet: return "active_set";
    case QpSolverKind::kInteriorPoint: return "ipm";
  }
  return "unknown";
}

bool parse_qp_solver_name(std::string_view name, QpSolverKind* kind) {
  constexpr QpSolverKind kAll[] = {QpSolverKind::kLeastDistance, QpSolverKind::kDualActiveSet,
                                   QpSolverKind::kInteriorPoint};
  return parse_name(name, kAll, qp_solver_name, kind);
}

const char* qp_structure_name(QpStructure structure) {
  switch (structure) {
    case QpStructure::kCondensed: return "condensed";
    case QpStructure::kStagewise: return "stagewise";
    case QpStructure::kAuto: return "auto";
  }
  return "unknown";
}

bool parse_qp_structure_name(std::string_view name, QpStructure* structure) {
  constexpr QpStructure kAll[] = {QpStructure::kCondensed, QpStructure::kStagewise, QpStructure::kAuto};
  return parse_name(name, kAll, qp_structure_name, structure);
}

bool use_stagewise(const MpcParams& params, int num_variables) {
  if (params.solver != QpSolverKind::kLeastDistance) return false;
  if (params.structure == QpStructure::kAuto) return num_variables >= kStagewiseFromVariables;
  return params.structure == QpStructure::kStagewise;
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("invalid MPC parameter: " + what);
}

}  // namespace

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
  require(p.horizon_override_steps >= 0 && p.horizon_override_steps <= kMaxHorizon,
          "horizon_steps must be in [0, " + std::to_string(kMaxHorizon) + "]");
  require(p.structure != QpStructure::kStagewise || p.solver == QpSolverKind::kLeastDistance,
          "structure stagewise needs solver least_distance");
}

}  // namespace cmpc
