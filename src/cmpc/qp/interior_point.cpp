#include "cmpc/qp/interior_point.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace cmpc {

namespace {

constexpr double kStepFraction = 0.99;         // fraction of the step to the boundary taken
constexpr double kSchurRegularisation = 1e-12;  // shift of S_E(j,j), relative to S_E(j,j)
constexpr double kSchurFloor = 1e-100;          // shift of S_E(j,j) for zero rows
constexpr double kNewtonRegularisation = 1e-15;  // shift of K / max(1, max diag H), grown on failure
constexpr int kMaxRegularisationAttempts = 5;
constexpr int kRefinementSweeps = 1;           // iterative refinement sweeps per Newton solve
constexpr double kMuFloor = 0.1;               // centring floor <= kMuFloor * tolerance * objective scale
constexpr double kMaxRelativeWeight = 1e12;    // cap on z/s |c_i|^2 / max(1, max diag H) set by the centring floor
constexpr double kFarkasTolerance = 1e-7;      // |A'z - C_E'y| max(1,|U|) <= tol (b'z - b_E'y)

// In-place lower Cholesky of the leading block; false if not positive definite.
bool cholesky_in_place(Eigen::Ref<Eigen::MatrixXd> A) {
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(A);
  return llt.info() == Eigen::Success && A.diagonal().minCoeff() > 0.0;
}

}  // namespace

InteriorPointSolver::InteriorPointSolver(int max_variables, int max_constraints, const QpSettings& settings)
    : settings_(settings),
      max_n_(std::max(1, max_variables)),
      max_m_(std::max(0, max_constraints)),
      ineq_row_(2 * max_m_),
      ineq_sign_(2 * max_m_),
      eq_row_(max_m_),
      working_set_(max_m_),
      K_(max_n_, max_n_),
      Cs_(max_m_, max_n_),
      V_(max_n_, max_m_),
      S_(max_m_, max_m_),
      x_(max_n_), y_(max_m_), s_(2 * max_m_), z_(2 * max_m_),
      dx_(max_n_), dy_(max_m_), ds_(2 * max_m_), dz_(2 * max_m_),
      rd_(max_n_), re_(max_m_), ri_(2 * max_m_), rc_(2 * max_m_),
      b_(2 * max_m_),
      cx_(max_m_),
      row_work_(max_m_),
      row_weight_(max_m_),
      row_norm_sq_(max_m_),
      rhs_n_(max_n_), corr_n_(max_n_), corr_e_(max_m_),
      hx_(max_n_), work_n_(max_n_),
      lambda_(max_m_) {}

QpInfo InteriorPointSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U) {
  if (C.rows() > max_m_) {
    m_ = 0;
    return QpInfo{};  // kInvalidInput
  }
  return solve(H, g, C, lb, ub, U, lambda_.head(C.rows()));
}

QpInfo InteriorPointSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                  Eigen::Ref<Eigen::VectorXd> lambda) {
  QpInfo info;
  n_ = m_ = p_ = e_ = 0;
  if (validate_qp(H, g, C, lb, ub, U.size(), max_n_, max_m_) != QpStatus::kOptimal) return info;
  if (lambda.size() != C.rows()) return info;
  n_ = static_cast<int>(H.rows());
  m_ = static_cast<int>(C.rows());
  const Problem qp{H, g, C, lb, ub};
  std::fill_n(working_set_.begin(), m_, kRowInactive);
  U.setZero();
  lambda.setZero();
  for (int i = 0; i < m_; ++i) {
    if (lb[i] > ub[i]) {
      info.status = QpStatus::kInfeasible;
      return info;
    }
  }
  {
    auto L = K_.topLeftCorner(n_, n_);  // H must be positive definite (same test as the active set)
    L.triangularView<Eigen::Lower>() = H.triangularView<Eigen::Lower>();
    if (!cholesky_in_place(L) || !cholesky_is_positive_definite(H, L)) {
      info.status = QpStatus::kNumericalFailure;
      return info;
    }
  }
  setup_rows(qp);
  info.status = QpStatus::kIterationLimit;
  initialize(qp);
  for (int it = 0; it <= settings_.ipm_max_iterations; ++it) {
    compute_residuals(qp);
    if (!x_.head(n_).allFinite()) {
      info.status = QpStatus::kNumericalFailure;
      break;
    }
    if (relative_residual(qp, &info) <= settings_.ipm_tolerance) {
      info.status = QpStatus::kOptimal;
      break;
    }
    if (farkas_certificate(qp)) {
      info.status = QpStatus::kInfeasible;
      break;
    }
    if (it == settings_.ipm_max_iterations) break;
    if (!factorize_newton(qp)) {
      info.status = QpStatus::kNumericalFailure;
      break;
    }
    predictor_corrector(qp);
    info.iterations = it + 1;
  }
  if (info.status == QpStatus::kNumericalFailure) return info;  // U, lambda stay 0
  relative_residual(qp, &info);
  U = x_.head(n_);
  row_multipliers(lambda);
  mark_working_set(qp, lambda);
  info.objective = 0.5 * x_.head(n_).dot(hx_.head(n_)) + g.dot(x_.head(n_));
  info.active_constraints = static_cast<int>(
      std::count_if(working_set_.begin(), working_set_.begin() + m_, [](std::int8_t w) { return w != 0; }));
  return info;
}

void InteriorPointSolver::setup_rows(const Problem& qp) {
  p_ = e_ = 0;
  for (int i = 0; i < m_; ++i) {
    row_norm_sq_[i] = qp.C.row(i).squaredNorm();
    if (qp.lb[i] == qp.ub[i]) {
      eq_row_[e_++] = i;
      continue;
    }
    if (std::isfinite(qp.lb[i])) {
      ineq_row_[p_] = i;
      ineq_sign_[p_] = +1;
      b_[p_++] = qp.lb[i];
    }
    if (std::isfinite(qp.ub[i])) {
      ineq_row_[p_] = i;
      ineq_sign_[p_] = -1;
      b_[p_++] = -qp.ub[i];
    }
  }
}

bool InteriorPointSolver::factorize_newton(const Problem& qp) {
  const int n = n_, m = m_, e = e_;
  // K = H + C' diag(w) C with w_i = sum of z_k / s_k over the inequalities of row i
  row_weight_.head(m).setZero();
  for (int k = 0; k < p_; ++k) row_weight_[ineq_row_[k]] += z_[k] / s_[k];
  row_work_.head(m) = row_weight_.head(m);
  auto K = K_.topLeftCorner(n, n);
  const double h_scale = std::max(1.0, qp.H.diagonal().maxCoeff());
  if (m > 0) {
    auto Cs = Cs_.topLeftCorner(m, n);
    row_work_.head(m) = row_work_.head(m).cwiseSqrt();
    for (int j = 0; j < n; ++j) Cs.col(j) = qp.C.col(j).cwiseProduct(row_work_.head(m));
  }
  // near convergence z/s spans many decades; a tiny diagonal shift (grown on failure) keeps
  // the factorisation alive, the outer iteration corrects the inexact Newton step
  bool factored = false;
  for (int attempt = 0; attempt < kMaxRegularisationAttempts && !factored; ++attempt) {
    K.triangularView<Eigen::Lower>() = qp.H.triangularView<Eigen::Lower>();
    for (int j = 0; m > 0 && j < n; ++j)
      K.col(j).tail(n - j).noalias() += Cs_.block(0, j, m, n - j).transpose() * Cs_.col(j).head(m);
    // first a shift negligible against H, then ones that grow with the largest weight
    const double k_scale = attempt == 0 ? h_scale : std::max(h_scale, K.diagonal().maxCoeff());
    const double shift = kNewtonRegularisation * std::pow(100.0, attempt) * k_scale;
    K.diagonal().array() += shift;
    factored = cholesky_in_place(K);
  }
  if (!factored) return false;
  if (e == 0) return true;
  auto V = V_.topLeftCorner(n, e);
  for (int j = 0; j < e; ++j) {
    V.col(j) = qp.C.row(eq_row_[j]).transpose();
    K.triangularView<Eigen::Lower>().solveInPlace(V.col(j));
  }
  auto S = S_.topLeftCorner(e, e);
  for (int j = 0; j < e; ++j)
    for (int i = j; i < e; ++i) S(i, j) = V.col(i).dot(V.col(j));
  // per-row relative shift: scale invariant, and keeps dependent (duplicate) rows factorable
  S.diagonal().array() += kSchurRegularisation * S.diagonal().array() + kSchurFloor;
  return cholesky_in_place(S);
}

void InteriorPointSolver::solve_factored(Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b) {
  // K x + C_E' y = a, C_E x = b with the factors: x = L^-T (w - V y), y = S^-1 (V'w - b), w = L^-1 a
  const int n = n_, e = e_;
  auto K = K_.topLeftCorner(n, n);
  K.triangularView<Eigen::Lower>().solveInPlace(a);
  if (e > 0) {
    auto V = V_.topLeftCorner(n, e);
    auto S = S_.topLeftCorner(e, e);
    b = -b;
    b.noalias() += V.transpose() * a;
    S.triangularView<Eigen::Lower>().solveInPlace(b);
    S.triangularView<Eigen::Lower>().transpose().solveInPlace(b);
    a.noalias() -= V * b;
  }
  K.triangularView<Eigen::Lower>().transpose().solveInPlace(a);
}

void InteriorPointSolver::solve_newton(const Problem& qp) {
  // reduced system: K dx + C_E' dy = -r_d + A' S^-1 (r_c - Z r_i),  C_E dx = -r_e
  const int n = n_, m = m_, e = e_, p = p_;
  row_work_.head(m).setZero();
  for (int k = 0; k < p; ++k) row_work_[ineq_row_[k]] += ineq_sign_[k] * (rc_[k] - z_[k] * ri_[k]) / s_[k];
  rhs_n_.head(n) = -rd_.head(n);
  if (m > 0) rhs_n_.head(n).noalias() += qp.C.transpose() * row_work_.head(m);
  dx_.head(n) = rhs_n_.head(n);
  dy_.head(e) = -re_.head(e);
  solve_factored(dx_.head(n), dy_.head(e));
  // iterative refinement against the unshifted K = H + C' diag(w) C: recovers the accuracy the
  // regularising shift costs near convergence
  for (int sweep = 0; sweep < kRefinementSweeps && m > 0; ++sweep) {
    row_work_.head(m).noalias() = qp.C * dx_.head(n);
    row_work_.head(m).array() *= row_weight_.head(m).array();
    corr_n_.head(n) = rhs_n_.head(n);
    corr_n_.head(n).noalias() -= qp.H.selfadjointView<Eigen::Lower>() * dx_.head(n);
    corr_n_.head(n).noalias() -= qp.C.transpose() * row_work_.head(m);
    for (int j = 0; j < e; ++j) {
      corr_n_.head(n) -= dy_[j] * qp.C.row(eq_row_[j]).transpose();
      corr_e_[j] = -re_[j] - qp.C.row(eq_row_[j]).dot(dx_.head(n));
    }
    solve_factored(corr_n_.head(n), corr_e_.head(e));
    dx_.head(n) += corr_n_.head(n);
    dy_.head(e) += corr_e_.head(e);
  }
  if (m == 0) return;
  row_work_.head(m).noalias() = qp.C * dx_.head(n);
  for (int k = 0; k < p; ++k) {
    ds_[k] = ineq_sign_[k] * row_work_[ineq_row_[k]] + ri_[k];
    dz_[k] = (rc_[k] - z_[k] * ds_[k]) / s_[k];
  }
}

void InteriorPointSolver::initialize(const Problem& qp) {
  // Nocedal & Wright (16.6): one affine step from x = 0, s = z = 1, then s, z pushed to >= 1.
  x_.head(n_).setZero();
  y_.head(e_).setZero();
  s_.head(p_).setOnes();
  z_.head(p_).setOnes();
  compute_residuals(qp);
  if (!factorize_newton(qp)) return;  // reported by the first iteration's factorisation
  rc_.head(p_) = -s_.head(p_).cwiseProduct(z_.head(p_));
  solve_newton(qp);
  x_.head(n_) += dx_.head(n_);
  y_.head(e_) += dy_.head(e_);
  s_.head(p_) = (s_.head(p_) + ds_.head(p_)).cwiseAbs().cwiseMax(1.0);
  z_.head(p_) = (z_.head(p_) + dz_.head(p_)).cwiseAbs().cwiseMax(1.0);
}

void InteriorPointSolver::compute_residuals(const Problem& qp) {
  const int n = n_, m = m_;
  hx_.head(n).noalias() = qp.H.selfadjointView<Eigen::Lower>() * x_.head(n);
  if (m > 0) cx_.head(m).noalias() = qp.C * x_.head(n);
  row_multipliers(lambda_.head(m));
  rd_.head(n) = hx_.head(n) + qp.g;
  if (m > 0) rd_.head(n).noalias() += qp.C.transpose() * lambda_.head(m);
  for (int j = 0; j < e_; ++j) re_[j] = cx_[eq_row_[j]] - qp.lb[eq_row_[j]];
  for (int k = 0; k < p_; ++k) ri_[k] = ineq_sign_[k] * cx_[ineq_row_[k]] - b_[k] - s_[k];
}

void InteriorPointSolver::row_multipliers(Eigen::Ref<Eigen::VectorXd> lambda) const {
  lambda.setZero();
  for (int j = 0; j < e_; ++j) lambda[eq_row_[j]] = y_[j];
  for (int k = 0; k < p_; ++k) lambda[ineq_row_[k]] -= ineq_sign_[k] * z_[k];
}

double InteriorPointSolver::relative_residual(const Problem& qp, QpInfo* info) {
  // C'lambda = r_d - H x - g (computed in compute_residuals)
  work_n_.head(n_) = rd_.head(n_) - hx_.head(n_) - qp.g;
  kkt_residuals(qp.C, qp.g, qp.lb, qp.ub, x_.head(n_), hx_.head(n_), cx_.head(m_), work_n_.head(n_),
                lambda_.head(m_), info);
  return std::max({info->stationarity, info->primal_infeasibility, info->dual_infeasibility,
                   info->complementarity});
}

bool InteriorPointSolver::farkas_certificate(const Problem& qp) const {
  // A'z - C_E'y = -C'lambda;  b'z - b_E'y > 0 certifies that no U is feasible
  if (m_ == 0) return false;
  double beta = b_.head(p_).dot(z_.head(p_));
  for (int j = 0; j < e_; ++j) beta -= qp.lb[eq_row_[j]] * y_[j];
  if (!(beta > 0.0)) return false;
  const double ray = (rd_.head(n_) - hx_.head(n_) - qp.g).lpNorm<Eigen::Infinity>();
  return ray * std::max(1.0, x_.head(n_).lpNorm<Eigen::Infinity>()) <= kFarkasTolerance * beta;
}

double InteriorPointSolver::step_to_boundary() const {
  double alpha = 1.0;
  for (int k = 0; k < p_; ++k) {
    if (ds_[k] < 0.0) alpha = std::min(alpha, -s_[k] / ds_[k]);
    if (dz_[k] < 0.0) alpha = std::min(alpha, -z_[k] / dz_[k]);
  }
  return alpha;
}

void InteriorPointSolver::predictor_corrector(const Problem& qp) {
  const int p = p_;
  // predictor (affine scaling)
  rc_.head(p) = -s_.head(p).cwiseProduct(z_.head(p));
  solve_newton(qp);
  if (p > 0) {
    const double mu = s_.head(p).dot(z_.head(p)) / p;
    const double alpha_aff = step_to_boundary();
    const double mu_aff =
        (s_.head(p) + alpha_aff * ds_.head(p)).dot(z_.head(p) + alpha_aff * dz_.head(p)) / p;
    const double target = std::pow(mu_aff / mu, 3) * mu;
    // corrector: second-order term and centring. The target of a pair is floored so that its
    // weight z/s in K stays <= kMaxRelativeWeight max(1, max diag H) / |c_i|^2: complementarity
    // far below the tolerance only ruins the conditioning of K and stalls the dual residual,
    // while pairs with tiny multipliers may still go as far as they need.
    // The floor is at most kMuFloor * tolerance (objective units), which also stops the dual
    // iterate drifting along rays of non-unique multipliers (LICQ-failing working sets).
    const double h_scale = std::max(1.0, qp.H.diagonal().maxCoeff());
    const double objective_scale = std::max({1.0, hx_.head(n_).lpNorm<Eigen::Infinity>(), qp.g.lpNorm<Eigen::Infinity>()}) *
                                   std::max(1.0, x_.head(n_).lpNorm<Eigen::Infinity>());
    const double global_floor = kMuFloor * settings_.ipm_tolerance * objective_scale;
    for (int k = 0; k < p; ++k) {
      const double pair_floor = z_[k] * z_[k] * row_norm_sq_[ineq_row_[k]] / (kMaxRelativeWeight * h_scale);
      rc_[k] = -s_[k] * z_[k] - ds_[k] * dz_[k] + std::max(target, std::min(pair_floor, global_floor));
    }
    solve_newton(qp);
  }
  const double alpha = p == 0 ? 1.0 : std::min(1.0, kStepFraction * step_to_boundary());
  x_.head(n_) += alpha * dx_.head(n_);
  y_.head(e_) += alpha * dy_.head(e_);
  s_.head(p) += alpha * ds_.head(p);
  z_.head(p) += alpha * dz_.head(p);
}

void InteriorPointSolver::mark_working_set(const Problem& qp, const Eigen::Ref<const Eigen::VectorXd>& lambda) {
  (void)qp;
  for (int j = 0; j < e_; ++j) working_set_[eq_row_[j]] = lambda[eq_row_[j]] > 0.0 ? kRowAtUpper : kRowAtLower;
  for (int k = 0; k < p_; ++k) {
    if (z_[k] > s_[k]) working_set_[ineq_row_[k]] = ineq_sign_[k] > 0 ? kRowAtLower : kRowAtUpper;
  }
}

}  // namespace cmpc
