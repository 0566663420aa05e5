#pragma once
// Immutable parameters of the convex MPC (Table I of the paper), validated once at construction.
#include <string>
#include <string_view>

#include "cmpc/common/contact_table.hpp"  // kMaxHorizon
#include "cmpc/mpc/srbd_model.hpp"

namespace YAML {
class Node;
}

namespace cmpc {

/// Which of our QP solvers the MPC uses (all solve the same condensed QP; config key mpc.solver:
/// least_distance, active_set or ipm).
enum class QpSolverKind {
  kLeastDistance,  ///< LeastDistanceSolver: dual active set in least-distance form (default, fastest)
  kDualActiveSet,  ///< DualActiveSetSolver: Goldfarb-Idnani with an explicit L^-T (the previous default)
  kInteriorPoint,  ///< InteriorPointSolver: Mehrotra primal-dual
};

/// The solver's config / command-line name: least_distance, active_set or ipm.
const char* qp_solver_name(QpSolverKind kind);
/// Inverse of qp_solver_name; false (kind unchanged) for any other string.
bool parse_qp_solver_name(std::string_view name, QpSolverKind* kind);
inline constexpr const char* kQpSolverNames = "least_distance, active_set or ipm";

struct MpcParams {
  SrbdBody body;                   ///< Table I: m = 43 kg, I = diag(0.41, 2.1, 2.1)
  double gravity_mps2 = 9.8;       ///< |g_z|; the gravity state holds -gravity_mps2
  double mu = 0.6;                 ///< friction coefficient (eqs. 23-24)
  double f_min_N = 10.0;           ///< eq. (22)
  double f_max_N = 666.0;          ///< eq. (22)
  double alpha = 1e-6;             ///< force weight, K = alpha I (eq. 28)
  StateVec weights = StateVec::Zero();  ///< diagonal of L per step (eq. 28); [12] must be 0
  int horizon = 10;                ///< k, steps
  double dt_s = 0.03;              ///< step length
  QpSolverKind solver = QpSolverKind::kLeastDistance;
  int qp_max_iterations = 500;
  bool warm_start = true;          ///< seed the QP with the previous active set, shifted
};

/// Table I defaults with the weights of config/controller.yaml.
MpcParams default_mpc_params();

/// Throws std::invalid_argument naming the first invalid parameter (mass <= 0, mu <= 0,
/// horizon outside [1, kMaxHorizon], f_min > f_max, negative weights, non-finite values, ...).
void validate(const MpcParams& params);

/// Reads the `mpc:` map of config/controller.yaml. `source` names the file in error messages;
/// unknown keys, wrong types and invalid values throw std::invalid_argument naming the field.
MpcParams mpc_params_from_yaml(const YAML::Node& mpc_node, const std::string& source);

}  // namespace cmpc
