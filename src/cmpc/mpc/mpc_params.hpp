#pragma once
// Immutable parameters of the convex MPC (Table I of the paper), validated once at construction.
// Read from the `mpc:` section of config/controller.yaml (src/cmpc/config/controller_file.hpp);
// the weights have no C++ default: tests that need them load the file.
#include <string>
#include <string_view>

#include "cmpc/common/contact_table.hpp"  // kMaxHorizon
#include "cmpc/mpc/srbd_model.hpp"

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

/// How the MPC poses its QP to the solver (config key mpc.structure: condensed, stagewise or auto).
/// Both give the same optimum (tests/mpc/stagewise_factor_test.cpp); they differ in cost.
enum class QpStructure {
  kCondensed,  ///< the dense condensed H of eq. (31), O(k^2) to build, O(n^3) to factor
  kStagewise,  ///< H never formed: a Riccati factor, O(k) (stagewise_factor.hpp); least_distance only
  kAuto,       ///< per update by the number of force variables (stagewise_from_variables)
};

/// The structure's config / command-line name: condensed, stagewise or auto.
const char* qp_structure_name(QpStructure structure);
/// Inverse of qp_structure_name; false (structure unchanged) for any other string.
bool parse_qp_structure_name(std::string_view name, QpStructure* structure);
inline constexpr const char* kQpStructureNames = "condensed, stagewise or auto";

/// The measured rule of QpStructure::kAuto (docs/benchmark.md, "Condensed or stage-wise"): the
/// stage-wise form from this many force variables on, the condensed one below.
inline constexpr int kStagewiseFromVariables = 25;

struct MpcParams {
  SrbdBody body;                   ///< Table I: m = 43 kg, I = diag(0.41, 2.1, 2.1)
  double gravity_mps2 = 9.8;       ///< |g_z|; the gravity state holds -gravity_mps2
  double mu = 0.6;                 ///< friction coefficient (eqs. 23-24)
  double f_min_N = 10.0;           ///< eq. (22)
  double f_max_N = 666.0;          ///< eq. (22)
  double alpha = 1e-6;             ///< force weight, K = alpha I (eq. 28)
  StateVec weights = StateVec::Zero();  ///< diagonal of L per step (eq. 28); [12] must be 0; no default (zero)
  int horizon = 10;                ///< k, steps (not a file key: each gait's horizon_steps, or horizon_override_steps)
  /// Key mpc.horizon_steps: 0, each gait's own horizon (one cycle, config/gaits.yaml); K > 0, K
  /// steps for every gait, each at its own step length (so a longer or shorter look-ahead).
  int horizon_override_steps = 0;
  double dt_s = 0.03;              ///< step length (not a file key: each gait's period_s / horizon_steps)
  QpSolverKind solver = QpSolverKind::kLeastDistance;
  QpStructure structure = QpStructure::kAuto;  ///< stagewise needs solver least_distance (auto falls back)
  int qp_max_iterations = 500;
  bool warm_start = true;          ///< seed the QP with the previous active set, shifted
};

/// Whether an update with this layout's `num_variables` force variables uses the stage-wise form.
bool use_stagewise(const MpcParams& params, int num_variables);

/// Throws std::invalid_argument naming the first invalid parameter (mass <= 0, mu <= 0,
/// horizon outside [1, kMaxHorizon], f_min > f_max, negative weights, non-finite values,
/// structure stagewise with a solver other than least_distance, ...).
void validate(const MpcParams& params);

}  // namespace cmpc
