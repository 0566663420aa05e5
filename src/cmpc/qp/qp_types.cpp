#include "cmpc/qp/qp_types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cmpc {

const char* qp_status_name(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNumericalFailure: return "numerical_failure";
    case QpStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

bool cholesky_is_positive_definite(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                   const Eigen::Ref<const Eigen::MatrixXd>& L) {
  const double max_h = H.diagonal().maxCoeff();
  const double min_pivot = L.diagonal().minCoeff();
  return max_h > 0.0 && min_pivot * min_pivot >= kPositiveDefiniteTolerance * max_h;
}

QpStatus validate_qp(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                     const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                     const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Index U_size, Eigen::Index max_variables,
                     Eigen::Index max_constraints) {
  const Eigen::Index n = H.rows(), m = C.rows();
  if (n < 1 || H.cols() != n || g.size() != n || U_size != n) return QpStatus::kInvalidInput;
  if (n > max_variables || m > max_constraints) return QpStatus::kInvalidInput;
  if ((m > 0 && C.cols() != n) || lb.size() != m || ub.size() != m) return QpStatus::kInvalidInput;
  if (!H.allFinite() || !g.allFinite() || !C.allFinite()) return QpStatus::kInvalidInput;
  for (Eigen::Index i = 0; i < m; ++i) {
    // NaN fails both comparisons; lb = +inf or ub = -inf is not a meaningful bound.
    if (!(lb[i] < HUGE_VAL) || !(ub[i] > -HUGE_VAL)) return QpStatus::kInvalidInput;
  }
  return QpStatus::kOptimal;
}

namespace {

// Scale of row i: |c_i|_inf max(1, |U|_inf) and its finite bounds, so that a row multiplied by
// any factor has the same relative violation (by design: scale-aware residuals).
double row_scale(double row_norm, double u_norm, double lb, double ub) {
  double s = row_norm * std::max(1.0, u_norm);
  if (std::isfinite(lb)) s = std::max(s, std::abs(lb));
  if (std::isfinite(ub)) s = std::max(s, std::abs(ub));
  return std::max(s, std::numeric_limits<double>::min());
}

}  // namespace

namespace {

// The residuals of kkt_residuals with |c_i|_inf given by row_norm(i).
template <class RowNorm>
void residuals(RowNorm row_norm_of, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
               const Eigen::Ref<const Eigen::VectorXd>& U, const Eigen::Ref<const Eigen::VectorXd>& HU,
               const Eigen::Ref<const Eigen::VectorXd>& CU, const Eigen::Ref<const Eigen::VectorXd>& Ctl,
               const Eigen::Ref<const Eigen::VectorXd>& lambda, QpInfo* info) {
  const Eigen::Index m = CU.size();
  const double stat_scale =
      std::max({1.0, HU.lpNorm<Eigen::Infinity>(), g.lpNorm<Eigen::Infinity>(), Ctl.lpNorm<Eigen::Infinity>()});
  double stat = 0.0;
  for (Eigen::Index j = 0; j < HU.size(); ++j) stat = std::max(stat, std::abs(HU[j] + g[j] + Ctl[j]));
  info->stationarity = stat / stat_scale;
  info->primal_infeasibility = info->dual_infeasibility = info->complementarity = 0.0;
  const double u_norm = U.lpNorm<Eigen::Infinity>();
  for (Eigen::Index i = 0; i < m; ++i) {
    const double row_norm = row_norm_of(i);
    const double scale = row_scale(row_norm, u_norm, lb[i], ub[i]);
    const double below = lb[i] - CU[i], above = CU[i] - ub[i];  // > 0: violated
    info->primal_infeasibility = std::max({info->primal_infeasibility, below / scale, above / scale});
    // A multiplier may only push against a finite bound: lambda < 0 needs lb, lambda > 0 needs ub.
    double sign_error = 0.0, comp = 0.0;
    if (lambda[i] < 0.0) {
      if (std::isfinite(lb[i])) comp = -lambda[i] * std::abs(below);
      else sign_error = -lambda[i];
    } else if (lambda[i] > 0.0) {
      if (std::isfinite(ub[i])) comp = lambda[i] * std::abs(above);
      else sign_error = lambda[i];
    }
    info->dual_infeasibility = std::max(info->dual_infeasibility, sign_error * row_norm / stat_scale);
    // a pair is complementary when its slack or its multiplier is negligible on its own scale
    const double distance = lambda[i] < 0.0 ? std::abs(below) : std::abs(above);
    const double pair = std::min(distance / scale, std::abs(lambda[i]) * row_norm / stat_scale);
    info->complementarity = std::max(info->complementarity, comp > 0.0 ? pair : 0.0);
  }
}

}  // namespace

void kkt_residuals(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& g,
                   const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                   const Eigen::Ref<const Eigen::VectorXd>& U, const Eigen::Ref<const Eigen::VectorXd>& HU,
                   const Eigen::Ref<const Eigen::VectorXd>& CU, const Eigen::Ref<const Eigen::VectorXd>& Ctl,
                   const Eigen::Ref<const Eigen::VectorXd>& lambda, QpInfo* info) {
  residuals([&](Eigen::Index i) { return C.row(i).lpNorm<Eigen::Infinity>(); }, g, lb, ub, U, HU, CU, Ctl, lambda,
            info);
}

void kkt_residuals_from_row_norms(const Eigen::Ref<const Eigen::VectorXd>& row_inf_norm,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub,
                                  const Eigen::Ref<const Eigen::VectorXd>& U,
                                  const Eigen::Ref<const Eigen::VectorXd>& HU,
                                  const Eigen::Ref<const Eigen::VectorXd>& CU,
                                  const Eigen::Ref<const Eigen::VectorXd>& Ctl,
                                  const Eigen::Ref<const Eigen::VectorXd>& lambda, QpInfo* info) {
  residuals([&](Eigen::Index i) { return row_inf_norm[i]; }, g, lb, ub, U, HU, CU, Ctl, lambda, info);
}

double kkt_tolerance_ratio(const QpInfo& info, const QpSettings& settings) {
  const double primal = std::max(info.primal_infeasibility, info.complementarity) / settings.primal_tolerance;
  const double dual = std::max(info.stationarity, info.dual_infeasibility) / settings.dual_tolerance;
  // NaN residuals (a broken point) must not pass: std::max would drop them
  if (std::isnan(primal) || std::isnan(dual)) return std::numeric_limits<double>::infinity();
  return std::max(primal, dual);
}

QpInfo check_kkt(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                 const Eigen::Ref<const Eigen::VectorXd>& ub, const Eigen::Ref<const Eigen::VectorXd>& U,
                 const Eigen::Ref<const Eigen::VectorXd>& lambda, double tolerance) {
  QpInfo info;
  const Eigen::Index n = H.rows(), m = C.rows();
  if (H.cols() != n || g.size() != n || U.size() != n || (m > 0 && C.cols() != n) || lb.size() != m ||
      ub.size() != m || lambda.size() != m)
    return info;  // kInvalidInput
  const Eigen::VectorXd HU = H * U;
  Eigen::VectorXd Ctl = Eigen::VectorXd::Zero(n);
  if (m > 0) Ctl = C.transpose() * lambda;
  const Eigen::VectorXd CU = C * U;
  info.objective = 0.5 * U.dot(HU) + g.dot(U);
  kkt_residuals(C, g, lb, ub, U, HU, CU, Ctl, lambda, &info);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double scale = row_scale(C.row(i).lpNorm<Eigen::Infinity>(), U.lpNorm<Eigen::Infinity>(), lb[i], ub[i]);
    if (std::min(std::abs(lb[i] - CU[i]), std::abs(CU[i] - ub[i])) <= tolerance * scale) ++info.active_constraints;
  }
  const bool ok = info.stationarity <= tolerance && info.primal_infeasibility <= tolerance &&
                  info.dual_infeasibility <= tolerance && info.complementarity <= tolerance;
  info.status = ok ? QpStatus::kOptimal : QpStatus::kNumericalFailure;
  return info;
}

}  // namespace cmpc
