#pragma once
// Common types of the project's dense QP solvers (dual active set and interior point).
//
// Problem form (docs/outputs.md, "The QP text file"):
//   minimise 0.5 U'HU + g'U  subject to  lb <= C U <= ub
// H (n x n) symmetric positive definite, g (n), C (m x n), lb/ub (m); lb may be -inf, ub +inf,
// lb == ub makes a row an equality. Multiplier convention (as OSQP/HPIPM): the KKT conditions
//   H U + g + C' lambda = 0,   lambda_i <= 0 where row i sits at lb_i,
//   lambda_i >= 0 where it sits at ub_i,   lambda_i = 0 where lb_i < c_i U < ub_i.
#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace cmpc {

/// Outcome of a solve (values follow HPIPM/OSQP: outcomes, not misuse, except kInvalidInput).
enum class QpStatus {
  kOptimal,           ///< KKT conditions hold to the settings' tolerances, as recomputed from the data.
  kInfeasible,        ///< No U satisfies lb <= C U <= ub (e.g. lb > ub, incompatible rows).
  kIterationLimit,    ///< max_iterations reached; U is the last (finite) iterate.
  kNumericalFailure,  ///< H not (numerically) positive definite, a breakdown of the method, or a final
                      ///< point whose residuals (reported in QpInfo) miss the tolerances even after
                      ///< refinement (ill-conditioned H, badly scaled rows).
  kInvalidInput,      ///< Sizes above capacity or inconsistent, NaN/inf in the data, lb = +inf.
};

/// Lower-case name of a status ("optimal", "infeasible", "iteration_limit", ...).
const char* qp_status_name(QpStatus status);

/// Side of a constraint row in a working set (one int8 per row, usable as warm start).
inline constexpr std::int8_t kRowInactive = 0;
inline constexpr std::int8_t kRowAtLower = -1;
inline constexpr std::int8_t kRowAtUpper = +1;

/// Working set: per row of C, kRowInactive, kRowAtLower or kRowAtUpper (equality rows: either).
using WorkingSetView = std::span<const std::int8_t>;

/// Default values of QpSettings, in one place.
inline constexpr int kDefaultMaxIterations = 1000;
inline constexpr double kDefaultPrimalTolerance = 1e-9;
inline constexpr double kDefaultDualTolerance = 1e-9;
inline constexpr double kDefaultDependenceTolerance = 1e-11;
inline constexpr double kDefaultIpmTolerance = 1e-9;
inline constexpr int kDefaultIpmMaxIterations = 100;

/// Settings shared by both solvers (each reads the fields that concern it).
struct QpSettings {
  int max_iterations = kDefaultMaxIterations;             ///< active set: cap on adds + drops
  double primal_tolerance = kDefaultPrimalTolerance;      ///< row violation allowed, relative to row norm and bound
  double dual_tolerance = kDefaultDualTolerance;          ///< multiplier sign error and stationarity allowed (relative)
  double dependence_tolerance = kDefaultDependenceTolerance;  ///< |new direction| / |row| below this = dependent row
  bool reuse_factorization = false;                       ///< active set: H equals the previous solve's H, skip Cholesky
  int ipm_max_iterations = kDefaultIpmMaxIterations;      ///< interior point: cap on Newton iterations
  double ipm_tolerance = kDefaultIpmTolerance;            ///< interior point: relative residual and gap to stop at
};

/// Result of a solve or of check_kkt. Residuals are relative and invariant to scaling a row of
/// C with its bounds; with S = max(1, |HU|, |g|, |C'lambda|) (inf-norms) and
/// r_i = max(|c_i|_inf max(1, |U|_inf), |lb_i|, |ub_i|) (finite bounds only):
struct QpInfo {
  QpStatus status = QpStatus::kInvalidInput;
  int iterations = 0;             ///< active set: adds + drops; interior point: Newton steps
  int active_constraints = 0;     ///< rows in the final working set (check_kkt: rows at a bound)
  double objective = 0.0;         ///< 0.5 U'HU + g'U
  double stationarity = 0.0;      ///< |HU + g + C'lambda|_inf / S
  double primal_infeasibility = 0.0;  ///< max_i (bound violation of row i) / r_i
  double dual_infeasibility = 0.0;    ///< max_i |lambda_i| |c_i|_inf / S over lambda_i pushing on an infinite bound
  double complementarity = 0.0;       ///< max_i min(d_i / r_i, |lambda_i| |c_i|_inf / S), d_i: distance of c_i U to the bound lambda_i pushes on
  double solve_time_us = 0.0;         ///< wall time of the solve in microseconds (filled by callers that time it)
};

/// Independent KKT certificate of (U, lambda) for the problem, computed without any solver
/// state: objective, the four relative residuals of QpInfo, the number of rows at a bound
/// (relative distance <= tolerance), and status kOptimal when all residuals are <= tolerance,
/// else kNumericalFailure (kInvalidInput on mismatched sizes). Uses the full H as given.
/// \param H n x n, g n, C m x n, lb m, ub m, U n, lambda m.
QpInfo check_kkt(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                 const Eigen::Ref<const Eigen::VectorXd>& ub, const Eigen::Ref<const Eigen::VectorXd>& U,
                 const Eigen::Ref<const Eigen::VectorXd>& lambda, double tolerance = 1e-6);

/// The residual part of check_kkt from precomputed products (HU = H U, CU = C U, Ctl = C'lambda),
/// allocation free, so solvers fill their QpInfo with the same definitions. Sets stationarity,
/// primal/dual infeasibility and complementarity of *info (not the status or objective).
void kkt_residuals(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& g,
                   const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                   const Eigen::Ref<const Eigen::VectorXd>& U, const Eigen::Ref<const Eigen::VectorXd>& HU,
                   const Eigen::Ref<const Eigen::VectorXd>& CU, const Eigen::Ref<const Eigen::VectorXd>& Ctl,
                   const Eigen::Ref<const Eigen::VectorXd>& lambda, QpInfo* info);

/// kkt_residuals with the rows' inf-norms |c_i|_inf given instead of C (for row-compressed C).
void kkt_residuals_from_row_norms(const Eigen::Ref<const Eigen::VectorXd>& row_inf_norm,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub,
                                  const Eigen::Ref<const Eigen::VectorXd>& U,
                                  const Eigen::Ref<const Eigen::VectorXd>& HU,
                                  const Eigen::Ref<const Eigen::VectorXd>& CU,
                                  const Eigen::Ref<const Eigen::VectorXd>& Ctl,
                                  const Eigen::Ref<const Eigen::VectorXd>& lambda, QpInfo* info);

/// How far the residuals of info exceed the active-set solvers' tolerances: the largest of
/// primal infeasibility and complementarity over settings.primal_tolerance and of stationarity
/// and dual infeasibility over settings.dual_tolerance. At most 1: the point may be reported
/// optimal; above 1 the active-set solvers refine it, and report kNumericalFailure if it stays.
double kkt_tolerance_ratio(const QpInfo& info, const QpSettings& settings);

/// Relative tolerance of the positive-definiteness test of cholesky_is_positive_definite.
inline constexpr double kPositiveDefiniteTolerance = 1e-14;

/// The solvers' one test that H is numerically positive definite, given L, the lower factor of a
/// Cholesky factorisation H = L L' that completed: max_i H_ii > 0 and
/// min_i L_ii^2 >= kPositiveDefiniteTolerance * max_i H_ii (a pivot that small means H is
/// singular to working precision). Reads the diagonals only; allocation free.
/// \param H n x n, L n x n (only their diagonals are read).
bool cholesky_is_positive_definite(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                   const Eigen::Ref<const Eigen::MatrixXd>& L);

/// Checks sizes against each other and against capacity, and that the data are finite (lb may
/// be -inf, ub +inf). Returns kOptimal when the problem is well-formed, else kInvalidInput.
/// Shared by the solvers; allocation free.
QpStatus validate_qp(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                     const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                     const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Index U_size, Eigen::Index max_variables,
                     Eigen::Index max_constraints);

}  // namespace cmpc
