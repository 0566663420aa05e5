#include "cmpc/qp/least_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmpc/qp/dual_steps.hpp"

namespace cmpc {

namespace {

// Dual-direction entries below this (relative to max |r|) count as zero in the ratio test.
constexpr double kRatioTolerance = 1e-14;
}  // namespace

// --- LeastDistanceSolver -------------------------------------------------------------------------

LeastDistanceSolver::LeastDistanceSolver(int max_variables, int max_constraints, const QpSettings& settings,
                                         ConstraintInput input)
    : settings_(settings),
      max_n_(std::max(1, max_variables)),
      max_m_(std::max(0, max_constraints)),
      dense_rows_(input == ConstraintInput::kCompressed ? 0 : max_m_,
                  input == ConstraintInput::kCompressed ? 0 : max_m_ * max_n_),
      dense_(max_n_),
      M_(max_n_, max_n_),
      R_(max_n_, max_n_),
      x0_(max_n_),
      u_(max_n_),
      x_(max_n_),
      cx_(max_m_),
      cx0_(max_m_),
      row_norm_(max_m_),
      lam_(max_n_),
      rhs_(max_n_),
      mp_(max_n_),
      w_(max_n_),
      r_(max_n_),
      z_(max_n_),
      work_(std::max(max_n_, max_m_)),
      work2_(max_n_),
      lambda_(max_m_),
      x_saved_(max_n_),
      lam_saved_(max_n_),
      active_row_(max_n_),
      active_side_(max_n_),
      working_set_(max_m_),
      ignored_row_(max_m_),
      equality_row_(max_m_) {}

QpInfo LeastDistanceSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                  WorkingSetView warm_start) {
  if (C.rows() > max_m_) {
    m_ = 0;
    return QpInfo{};  // kInvalidInput
  }
  return solve(H, g, C, lb, ub, U, lambda_.head(C.rows()), warm_start);
}

QpInfo LeastDistanceSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                  Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start) {
  n_ = m_ = q_ = 0;
  if (validate_qp(H, g, C, lb, ub, U.size(), max_n_, max_m_) != QpStatus::kOptimal) return QpInfo{};
  if (!dense_rows_.assign(C)) return QpInfo{};
  CompressedRowsView view = dense_rows_.view();
  view.cols = static_cast<int>(H.rows());  // C may be 0 x anything when m = 0
  return solve(H, g, view, lb, ub, U, lambda, warm_start);
}

bool LeastDistanceSolver::accept_problem(Eigen::Index n, const Eigen::Ref<const Eigen::VectorXd>& g,
                                         const CompressedRowsView& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                                         const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Index U_size,
                                         Eigen::Index lambda_size, WorkingSetView warm_start) {
  // sizes, capacity and finiteness (g, the nonzeros of C, the bounds)
  n_ = m_ = q_ = 0;
  const Eigen::Index m = C.rows;
  if (n < 1 || g.size() != n || U_size != n || n > max_n_ || m > max_m_ || m < 0) return false;
  if ((m > 0 && C.cols != n) || lb.size() != m || ub.size() != m || lambda_size != m) return false;
  if (!warm_start.empty() && static_cast<Eigen::Index>(warm_start.size()) != m) return false;
  if (!g.allFinite()) return false;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!(lb[i] < HUGE_VAL) || !(ub[i] > -HUGE_VAL)) return false;
    for (int t = C.row_start[i]; t < C.row_start[i + 1]; ++t)
      if (!std::isfinite(C.value[t]) || C.col[t] < 0 || C.col[t] >= n) return false;
  }
  n_ = static_cast<int>(n);
  m_ = static_cast<int>(m);
  C_ = C;
  std::fill_n(working_set_.begin(), m_, kRowInactive);
  return true;
}

QpInfo LeastDistanceSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& g, const CompressedRowsView& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                  Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start) {
  QpInfo info;
  const Eigen::Index n = H.rows();
  if (H.cols() != n || !accept_problem(n, g, C, lb, ub, U.size(), lambda.size(), warm_start)) return info;
  // H's lower triangle is checked for NaN/inf only when the factorisation fails: a non-finite
  // entry there always reaches a pivot (L_ii^2 = H_ii - sum_k L_ik^2) or fails it
  if (!dense_.factorize(H)) {
    info.status = QpStatus::kNumericalFailure;
    U.setZero();
    lambda.setZero();
    for (Eigen::Index j = 0; j < n; ++j)
      if (!H.col(j).tail(n - j).allFinite()) info.status = QpStatus::kInvalidInput;
    if (info.status == QpStatus::kInvalidInput) n_ = m_ = 0;
    return info;
  }
  return run(dense_, g, lb, ub, U, lambda, warm_start);
}

QpInfo LeastDistanceSolver::solve(HessianFactor& factor, const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const CompressedRowsView& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                  Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start) {
  if (!accept_problem(factor.size(), g, C, lb, ub, U.size(), lambda.size(), warm_start)) return QpInfo{};
  return run(factor, g, lb, ub, U, lambda, warm_start);
}

QpInfo LeastDistanceSolver::run(HessianFactor& factor, const Eigen::Ref<const Eigen::VectorXd>& g,
                                const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                                Eigen::Ref<Eigen::VectorXd> U, Eigen::Ref<Eigen::VectorXd> lambda,
                                WorkingSetView warm_start) {
  QpInfo info;
  factor_ = &factor;
  info.status = prepare(g, lb, ub);
  int iterations = 0;
  if (info.status == QpStatus::kOptimal) {
    if (!warm_start.empty()) apply_warm_start(lb, ub, warm_start, &iterations);
    info.status = iterate(lb, ub, &iterations);
  }
  info.iterations = iterations;
  finish(g, lb, ub, U, lambda, &info);
  return info;
}

QpStatus LeastDistanceSolver::prepare(const Eigen::Ref<const Eigen::VectorXd>& g,
                                      const Eigen::Ref<const Eigen::VectorXd>& lb,
                                      const Eigen::Ref<const Eigen::VectorXd>& ub) {
  const int n = n_, m = m_;
  // unconstrained minimiser x0 = -L^-T L^-1 g; the iterate starts there (u = 0)
  x0_.head(n) = -g;
  factor_->lower_solve(x0_.head(n), {0, n});
  factor_->upper_solve(x0_.head(n));
  x_.head(n) = x0_.head(n);
  u_.head(n).setZero();
  QpStatus status = QpStatus::kOptimal;
  for (int i = 0; i < m; ++i) {
    double cx = 0.0, norm2 = 0.0;
    for (int t = C_.row_start[i]; t < C_.row_start[i + 1]; ++t) {
      cx += C_.value[t] * x0_[C_.col[t]];
      norm2 += C_.value[t] * C_.value[t];
    }
    cx0_[i] = cx_[i] = cx;
    row_norm_[i] = std::sqrt(norm2);
    if (!dual_steps::classify_row(lb[i], ub[i], row_norm_[i], settings_.primal_tolerance, &equality_row_[i],
                                  &ignored_row_[i]))
      status = QpStatus::kInfeasible;
  }
  return status;
}

void LeastDistanceSolver::load_row(int row, std::int8_t side, const Eigen::Ref<const Eigen::VectorXd>& lb,
                                   const Eigen::Ref<const Eigen::VectorXd>& ub) {
  // side -1 (lower): a = +c_i, b = lb_i; side +1 (upper): a = -c_i, b = -ub_i; a U >= b
  const int n = n_;
  const double sign = side < 0 ? 1.0 : -1.0;
  const int begin = C_.row_start[row], end = C_.row_start[row + 1];
  mp_.head(n).setZero();
  for (int t = begin; t < end; ++t) mp_[C_.col[t]] = sign * C_.value[t];
  // m_p = L^-1 a; the factor says where the result can be nonzero (dense: from the row's first
  // nonzero column on; stage-wise: up to the end of the row's step)
  cand_range_ = factor_->lower_solve(mp_.head(n), end > begin ? IndexRange{C_.col[begin], C_.col[end - 1] + 1}
                                                               : IndexRange{0, n});
  cand_row_ = row;
  cand_side_ = side;
  cand_rhs_ = (side < 0 ? lb[row] : -ub[row]) - sign * cx0_[row];
  cand_norm_ = mp_.head(n).norm();
}

void LeastDistanceSolver::compute_directions() {
  // w = R^-1 M_W' m_p, r = R^-T w (= (M_W'M_W)^-1 M_W' m_p), z = m_p - M_W r
  const int n = n_, q = q_;
  const auto M = M_.topLeftCorner(n, q);
  z_.head(n) = mp_.head(n);
  if (q > 0) {
    const int s = cand_range_.begin, len = cand_range_.end - cand_range_.begin;
    w_.head(q).noalias() = M.middleRows(s, len).transpose() * mp_.segment(s, len);
    const auto R = R_.topLeftCorner(q, q);
    R.triangularView<Eigen::Lower>().solveInPlace(w_.head(q));
    r_.head(q) = w_.head(q);
    R.triangularView<Eigen::Lower>().transpose().solveInPlace(r_.head(q));
    z_.head(n).noalias() -= M * r_.head(q);
  }
  z_norm2_ = z_.head(n).squaredNorm();
}

bool LeastDistanceSolver::candidate_is_dependent() const {
  // n active rows span R^n: any further row depends on them, whatever rounding left in z (the
  // fuzzer found badly scaled rows whose z stayed above the tolerance, and M_ has n columns).
  if (q_ >= n_) return true;
  return std::sqrt(z_norm2_) <= settings_.dependence_tolerance * cand_norm_;
}

void LeastDistanceSolver::append_candidate(double multiplier) {
  const int n = n_, q = q_;
  M_.col(q).head(n) = mp_.head(n);
  R_.row(q).head(q) = w_.head(q).transpose();
  R_(q, q) = std::sqrt(z_norm2_);
  active_row_[q] = cand_row_;
  active_side_[q] = cand_side_;
  lam_[q] = multiplier;
  rhs_[q] = cand_rhs_;
  working_set_[cand_row_] = cand_side_;
  ++q_;
}

void LeastDistanceSolver::drop(int position) {
  const int n = n_, q = q_, j = position;
  working_set_[active_row_[j]] = kRowInactive;
  // the column of R below the diagonal that leaves with row j: R(i, j), i > j
  const int s = q - 1 - j;
  for (int i = 0; i < s; ++i) work2_[i] = R_(j + 1 + i, j);
  for (int i = j + 1; i < q; ++i) {
    M_.col(i - 1).head(n) = M_.col(i).head(n);
    R_.row(i - 1).head(j) = R_.row(i).head(j);
    for (int c = j + 1; c <= i; ++c) R_(i - 1, c - 1) = R_(i, c);
    active_row_[i - 1] = active_row_[i];
    active_side_[i - 1] = active_side_[i];
    lam_[i - 1] = lam_[i];
    rhs_[i - 1] = rhs_[i];
  }
  --q_;
  // trailing block T (s x s, from (j, j)): T T' + l l' by Givens rotations of [T l]'s columns
  for (int k = 0; k < s; ++k) {
    const double a = R_(j + k, j + k), b = work2_[k];
    if (b == 0.0) continue;
    const double rho = std::hypot(a, b);
    const double c = a / rho, sn = b / rho;
    R_(j + k, j + k) = rho;
    for (int i = k + 1; i < s; ++i) {
      const double t = R_(j + i, j + k);
      R_(j + i, j + k) = c * t + sn * work2_[i];
      work2_[i] = -sn * t + c * work2_[i];
    }
  }
}

void LeastDistanceSolver::update_primal() {
  const int n = n_;
  work_.head(n) = u_.head(n);
  factor_->upper_solve(work_.head(n));
  x_.head(n) = x0_.head(n) + work_.head(n);
  for (int i = 0; i < m_; ++i) {
    double sum = 0.0;
    for (int t = C_.row_start[i]; t < C_.row_start[i + 1]; ++t) sum += C_.value[t] * x_[C_.col[t]];
    cx_[i] = sum;
  }
}

void LeastDistanceSolver::solve_equality_subproblem() {
  // the working rows at equality: M_W'u = rhs with u = M_W lam, so (R R') lam = rhs
  const int n = n_, q = q_;
  const auto R = R_.topLeftCorner(q, q);
  lam_.head(q) = rhs_.head(q);
  R.triangularView<Eigen::Lower>().solveInPlace(lam_.head(q));
  R.triangularView<Eigen::Lower>().transpose().solveInPlace(lam_.head(q));
  u_.head(n).noalias() = M_.topLeftCorner(n, q) * lam_.head(q);
}

int LeastDistanceSolver::most_negative_multiplier() const {
  return dual_steps::most_negative_multiplier(q_, lam_.data(), lam_.head(q_).lpNorm<Eigen::Infinity>(),
                                              active_row_.data(), equality_row_.data(), settings_.dual_tolerance);
}

void LeastDistanceSolver::apply_warm_start(const Eigen::Ref<const Eigen::VectorXd>& lb,
                                           const Eigen::Ref<const Eigen::VectorXd>& ub, WorkingSetView warm_start,
                                           int* iterations) {
  for (int pass = 0; pass < 2; ++pass) {  // equality rows first
    for (int i = 0; i < m_ && q_ < n_; ++i) {
      const std::int8_t side = warm_start[i];
      if (!dual_steps::warm_start_row_usable(side, pass, equality_row_[i], ignored_row_[i], lb[i], ub[i])) continue;
      load_row(i, side, lb, ub);
      compute_directions();
      if (candidate_is_dependent()) continue;
      append_candidate(0.0);
    }
  }
  if (q_ == 0) return;
  solve_equality_subproblem();
  for (int k = most_negative_multiplier(); k >= 0; k = most_negative_multiplier()) {
    drop(k);
    solve_equality_subproblem();
    ++*iterations;
  }
  update_primal();
}

int LeastDistanceSolver::most_violated_row(const Eigen::Ref<const Eigen::VectorXd>& lb,
                                              const Eigen::Ref<const Eigen::VectorXd>& ub, std::int8_t* side) const {
  return dual_steps::most_violated_row(m_, cx_.data(), row_norm_.data(), lb.data(), ub.data(), working_set_.data(),
                                       ignored_row_.data(), settings_.primal_tolerance, side);
}

LeastDistanceSolver::StepKind LeastDistanceSolver::add_candidate(int* iterations) {
  // Goldfarb-Idnani step 2 in least-distance coordinates: partial steps drop blocking rows
  // until the full step adds the candidate.
  const int n = n_;
  double lam_plus = 0.0;
  while (*iterations < settings_.max_iterations) {
    compute_directions();
    const int q = q_;
    const dual_steps::BlockingRow blocking =
        dual_steps::dual_ratio_test(q, lam_.data(), r_.data(), active_row_.data(), equality_row_.data(), kRatioTolerance);
    const double t1 = blocking.step;
    const int block = blocking.position;
    ++*iterations;
    if (candidate_is_dependent()) {
      if (block < 0) return StepKind::kInfeasible;
      lam_.head(q) -= t1 * r_.head(q);  // pure dual step
      lam_plus += t1;
      drop(block);
      continue;
    }
    const double slack = std::max(0.0, cand_rhs_ - mp_.head(n).dot(u_.head(n)));
    const double t2 = slack / z_norm2_;
    const double t = std::min(t1, t2);
    u_.head(n) += t * z_.head(n);
    lam_.head(q) -= t * r_.head(q);
    lam_plus += t;
    if (t2 <= t1) {
      append_candidate(lam_plus);
      return StepKind::kFull;
    }
    drop(block);
  }
  return StepKind::kBudget;
}

QpStatus LeastDistanceSolver::iterate(const Eigen::Ref<const Eigen::VectorXd>& lb,
                                      const Eigen::Ref<const Eigen::VectorXd>& ub, int* iterations) {
  if (m_ == 0) return QpStatus::kOptimal;
  for (;;) {
    std::int8_t side = kRowInactive;
    const int p = most_violated_row(lb, ub, &side);
    if (p < 0) return QpStatus::kOptimal;
    if (*iterations >= settings_.max_iterations) return QpStatus::kIterationLimit;
    load_row(p, side, lb, ub);
    const StepKind step = add_candidate(iterations);
    if (step == StepKind::kInfeasible) return QpStatus::kInfeasible;
    update_primal();
    if (!x_.head(n_).allFinite()) return QpStatus::kNumericalFailure;
    if (step == StepKind::kBudget) return QpStatus::kIterationLimit;
  }
}

void LeastDistanceSolver::finish(const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const Eigen::Ref<const Eigen::VectorXd>& lb,
                                 const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                 Eigen::Ref<Eigen::VectorXd> lambda, QpInfo* info) {
  const int n = n_;
  if (!x_.head(n).allFinite()) {
    x_.head(n).setZero();
    info->status = QpStatus::kNumericalFailure;
  }
  evaluate(g, lb, ub, lambda, info);
  // The iterate x = x0 + L^-T u carries cond(H) times the rounding of x0 = -H^-1 g, and the
  // stopping test saw C x of that iterate only: with cond(H) ~ 1e9 or rows scaled over 1e+-6 it
  // stops with rows violated by 1e-6 and more. Refinement on the final working set recovers the
  // accuracy; the MPC's well-conditioned QPs meet the tolerances at once and never pay for it.
  // A point that still misses them is not optimal (never a silent wrong answer).
  dual_steps::refine_until_within_tolerance(
      settings_, info,
      [&] {
        x_saved_.head(n) = x_.head(n);
        lam_saved_.head(q_) = lam_.head(q_);
      },
      [&] {
        x_.head(n) = x_saved_.head(n);
        lam_.head(q_) = lam_saved_.head(q_);
      },
      [&] { refine_on_working_set(g, lb, ub); }, [&] { evaluate(g, lb, ub, lambda, info); });
  U = x_.head(n);
  info->active_constraints = q_;
}

void LeastDistanceSolver::evaluate(const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::VectorXd>& lb,
                                   const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> lambda,
                                   QpInfo* info) {
  const int n = n_, m = m_;
  lambda.setZero();
  for (int j = 0; j < q_; ++j) lambda[active_row_[j]] = active_side_[j] * lam_[j];
  // residuals from the data (H, C), not from the factorisation
  factor_->multiply(x_.head(n), work_.head(n));  // H U, from the data
  work2_.head(n).setZero();                                                  // C' lambda
  for (int i = 0; i < m; ++i) {
    double sum = 0.0, inf_norm = 0.0;
    for (int t = C_.row_start[i]; t < C_.row_start[i + 1]; ++t) {
      sum += C_.value[t] * x_[C_.col[t]];
      inf_norm = std::max(inf_norm, std::abs(C_.value[t]));
      if (lambda[i] != 0.0) work2_[C_.col[t]] += C_.value[t] * lambda[i];
    }
    cx_[i] = sum;
    row_norm_[i] = inf_norm;  // now the inf-norm, as kkt_residuals wants
  }
  info->objective = 0.5 * x_.head(n).dot(work_.head(n)) + g.dot(x_.head(n));
  kkt_residuals_from_row_norms(row_norm_.head(m), g, lb, ub, x_.head(n), work_.head(n), cx_.head(m), work2_.head(n),
                               lambda, info);
}

void LeastDistanceSolver::refine_on_working_set(const Eigen::Ref<const Eigen::VectorXd>& g,
                                                const Eigen::Ref<const Eigen::VectorXd>& lb,
                                                const Eigen::Ref<const Eigen::VectorXd>& ub) {
  // One step of iterative refinement on the KKT system of the working set (rows a_j U >= b_j
  // held at equality, multipliers lam >= 0): with the data's residuals
  //   r = -(H x + g - A'lam) = -(H x + g + C'lambda),   e_j = b_j - a_j x,
  // the correction solves H dx - A'dlam = r, A dx = e through the factors already at hand
  // (H = L L', M = L^-1 A', M'M = R R'): v = L^-1 r, dlam = (R R')^-1 (e - M'v), dx = L^-T (v + M dlam).
  // Uses H x (work_), C'lambda (work2_) and C x (cx_) as evaluate() left them.
  const int n = n_, q = q_;
  z_.head(n) = -(work_.head(n) + g + work2_.head(n));
  factor_->lower_solve(z_.head(n), {0, n});
  if (q > 0) {
    const auto M = M_.topLeftCorner(n, q);
    const auto R = R_.topLeftCorner(q, q);
    for (int j = 0; j < q; ++j) {
      const int row = active_row_[j];
      w_[j] = active_side_[j] < 0 ? lb[row] - cx_[row] : cx_[row] - ub[row];
    }
    w_.head(q).noalias() -= M.transpose() * z_.head(n);
    R.triangularView<Eigen::Lower>().solveInPlace(w_.head(q));
    R.triangularView<Eigen::Lower>().transpose().solveInPlace(w_.head(q));
    z_.head(n).noalias() += M * w_.head(q);
    lam_.head(q) += w_.head(q);
  }
  factor_->upper_solve(z_.head(n));
  x_.head(n) += z_.head(n);
}

}  // namespace cmpc
