#include "cmpc/qp/dual_active_set.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cmpc/qp/dual_steps.hpp"

namespace cmpc {

namespace {

// Dual-direction entries below this (relative to max |r|) count as zero in the ratio test.
constexpr double kRatioTolerance = 1e-14;
// C is handled row-compressed when at most this fraction of its entries is nonzero.
constexpr double kSparseFraction = 0.25;
}  // namespace

DualActiveSetSolver::DualActiveSetSolver(int max_variables, int max_constraints, const QpSettings& settings)
    : settings_(settings),
      max_n_(std::max(1, max_variables)),
      max_m_(std::max(0, max_constraints)),
      L_(max_n_, max_n_),
      J0_(max_n_, max_n_),
      J_(max_n_, max_n_),
      R_(max_n_, max_n_),
      x_(max_n_),
      cx_(max_m_),
      row_norm_(max_m_),
      normal_(max_n_),
      d_(max_n_),
      z_(max_n_),
      r_(max_n_),
      u_(max_n_),
      work_n_(max_n_),
      work_n2_(max_n_),
      lambda_(max_m_),
      x_saved_(max_n_),
      u_saved_(max_n_),
      active_row_(max_n_),
      active_side_(max_n_),
      working_set_(max_m_),
      ignored_row_(max_m_),
      equality_row_(max_m_),
      // the compressed path is taken only for a C with at most kSparseFraction of its entries nonzero
      sparse_C_(max_m_, static_cast<int>(kSparseFraction * static_cast<double>(max_m_) * max_n_)) {}

QpInfo DualActiveSetSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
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

QpInfo DualActiveSetSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                                  const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                  Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start) {
  QpInfo info;
  n_ = m_ = q_ = 0;
  if (validate_qp(H, g, C, lb, ub, U.size(), max_n_, max_m_) != QpStatus::kOptimal) return info;
  if (lambda.size() != C.rows()) return info;
  if (!warm_start.empty() && static_cast<Eigen::Index>(warm_start.size()) != C.rows()) return info;
  n_ = static_cast<int>(H.rows());
  m_ = static_cast<int>(C.rows());
  std::fill_n(working_set_.begin(), m_, kRowInactive);
  info.status = prepare(H, g, C, lb, ub);
  if (info.status == QpStatus::kNumericalFailure) {
    U.setZero();
    lambda.setZero();
    return info;
  }
  int iterations = 0;
  if (info.status == QpStatus::kOptimal) {
    if (!warm_start.empty()) apply_warm_start(C, lb, ub, g, warm_start, &iterations);
    info.status = iterate(C, lb, ub, &iterations);
  }
  info.iterations = iterations;
  finish(H, g, C, lb, ub, U, lambda, &info);
  return info;
}

QpStatus DualActiveSetSolver::prepare(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                      const Eigen::Ref<const Eigen::VectorXd>& g,
                                      const Eigen::Ref<const Eigen::MatrixXd>& C,
                                      const Eigen::Ref<const Eigen::VectorXd>& lb,
                                      const Eigen::Ref<const Eigen::VectorXd>& ub) {
  const int n = n_, m = m_;
  if (!(settings_.reuse_factorization && factored_n_ == n) && !factorize(H)) return QpStatus::kNumericalFailure;
  auto J = J_.topLeftCorner(n, n);
  J.triangularView<Eigen::Upper>() = J0_.topLeftCorner(n, n).triangularView<Eigen::Upper>();
  J.triangularView<Eigen::StrictlyLower>().setZero();
  q_ = 0;
  // unconstrained minimiser x = -H^-1 g = -J J' g
  work_n_.head(n).noalias() = J.triangularView<Eigen::Upper>().transpose() * g;
  x_.head(n).noalias() = J.triangularView<Eigen::Upper>() * work_n_.head(n);
  x_.head(n) *= -1.0;
  if (m == 0) return QpStatus::kOptimal;
  build_sparse_rows(C);
  multiply_C(C);
  QpStatus status = QpStatus::kOptimal;
  row_norm_.head(m) = C.rowwise().norm();
  for (int i = 0; i < m; ++i)
    if (!dual_steps::classify_row(lb[i], ub[i], row_norm_[i], settings_.primal_tolerance, &equality_row_[i],
                                  &ignored_row_[i]))
      status = QpStatus::kInfeasible;
  return status;
}

bool DualActiveSetSolver::factorize(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const int n = n_;
  factored_n_ = -1;
  Eigen::Ref<Eigen::MatrixXd> L(L_.topLeftCorner(n, n));
  L.triangularView<Eigen::Lower>() = H.triangularView<Eigen::Lower>();
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(L);  // in place, no allocation
  if (llt.info() != Eigen::Success || !cholesky_is_positive_definite(H, L)) return false;
  // J0 = L^-T = U^-1 with U = L' upper: column j is X(0:j-1, j) = -X(0:j-1, 0:j-1) U(0:j-1, j) / U(j, j),
  // one triangular matrix-vector product per column (faster than n triangular solves)
  auto J0 = J0_.topLeftCorner(n, n);
  for (int j = 0; j < n; ++j) {
    const double inv_diag = 1.0 / L(j, j);
    work_n_.head(j) = L.row(j).head(j).transpose();
    J0.col(j).head(j).noalias() = J0.topLeftCorner(j, j).triangularView<Eigen::Upper>() * work_n_.head(j);
    J0.col(j).head(j) *= -inv_diag;
    J0(j, j) = inv_diag;
    J0.col(j).tail(n - j - 1).setZero();
  }
  factored_n_ = n;
  return true;
}

void DualActiveSetSolver::load_normal(const Eigen::Ref<const Eigen::MatrixXd>& C, int row, std::int8_t side) {
  // side -1 (lower): c_i U >= lb_i, normal +c_i; side +1 (upper): -c_i U >= -ub_i, normal -c_i
  normal_.head(n_) = C.row(row).transpose();
  if (side > 0) normal_.head(n_) *= -1.0;
  candidate_row_ = row;
  candidate_side_ = side;
}

void DualActiveSetSolver::build_sparse_rows(const Eigen::Ref<const Eigen::MatrixXd>& C) {
  // compressed rows when C is sparse (friction rows of a condensed MPC touch 2-3 forces); a C
  // denser than kSparseFraction of the largest one does not fit the storage and stays dense
  const int n = n_, m = m_;
  sparse_rows_ = sparse_C_.assign(C) && sparse_C_.view().row_start[m] <= kSparseFraction * static_cast<double>(m) * n;
}

void DualActiveSetSolver::multiply_C(const Eigen::Ref<const Eigen::MatrixXd>& C) {
  if (!sparse_rows_) {
    cx_.head(m_).noalias() = C * x_.head(n_);
    return;
  }
  const CompressedRowsView rows = sparse_C_.view();
  for (int i = 0; i < m_; ++i) {
    double sum = 0.0;
    for (int t = rows.row_start[i]; t < rows.row_start[i + 1]; ++t) sum += rows.value[t] * x_[rows.col[t]];
    cx_[i] = sum;
  }
}

void DualActiveSetSolver::compute_directions() {
  const int n = n_, q = q_, nq = n - q;
  auto J = J_.topLeftCorner(n, n);
  if (sparse_rows_) {  // J' n as a combination of the few rows of J the normal touches
    d_.head(n).setZero();
    const double sign = candidate_side_ > 0 ? -1.0 : 1.0;
    const CompressedRowsView rows = sparse_C_.view();
    for (int t = rows.row_start[candidate_row_]; t < rows.row_start[candidate_row_ + 1]; ++t)
      d_.head(n) += (sign * rows.value[t]) * J.row(rows.col[t]).transpose();
  } else {
    d_.head(n).noalias() = J.transpose() * normal_.head(n);
  }
  if (nq > 0) z_.head(n).noalias() = J.rightCols(nq) * d_.segment(q, nq);
  else z_.head(n).setZero();
  r_.head(q) = d_.head(q);
  R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
}

bool DualActiveSetSolver::normal_is_dependent() const {
  const int n = n_, q = q_;
  const double d2 = d_.segment(q, n - q).norm();
  return d2 <= settings_.dependence_tolerance * d_.head(n).norm();
}

void DualActiveSetSolver::append_to_working_set(int row, std::int8_t side, double multiplier) {
  const int n = n_, q = q_, nq = n - q;
  auto J = J_.topLeftCorner(n, n);
  // Householder reflection P = I - beta v v' on the columns q.. of J with P d2 = alpha e1
  auto d2 = d_.segment(q, nq);
  const double sigma = d2.norm();
  // with one trailing column there is nothing to reflect: d2 = (d2[0])
  const double alpha = nq == 1 ? d2[0] : (d2[0] > 0.0 ? -sigma : sigma);
  if (nq > 1) {
    const double beta = 1.0 / (sigma * (sigma + std::abs(d2[0])));
    d2[0] -= alpha;  // d2 now holds v
    // J2 v = J2 d2 - alpha J2 e1 = z - alpha J(:, q)
    work_n_.head(n) = z_.head(n) - alpha * J.col(q);
    for (int j = 0; j < nq; ++j) J.col(q + j) -= (beta * d2[j]) * work_n_.head(n);
  }
  R_.col(q).head(q) = d_.head(q);
  R_(q, q) = alpha;
  active_row_[q] = row;
  active_side_[q] = side;
  u_[q] = multiplier;
  working_set_[row] = side;
  ++q_;
}

void DualActiveSetSolver::drop_from_working_set(int position) {
  const int n = n_;
  working_set_[active_row_[position]] = kRowInactive;
  for (int j = position; j < q_ - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_row_[j] = active_row_[j + 1];
    active_side_[j] = active_side_[j + 1];
    u_[j] = u_[j + 1];
  }
  --q_;
  const int q = q_;
  auto J = J_.topLeftCorner(n, n);
  // R is upper Hessenberg from column `position`: Givens rotations on rows (i, i+1)
  for (int i = position; i < q; ++i) {
    const double a = R_(i, i), b = R_(i + 1, i);
    const double rho = std::hypot(a, b);
    if (rho == 0.0) continue;
    const double c = a / rho, s = b / rho;
    R_(i, i) = rho;
    R_(i + 1, i) = 0.0;
    for (int k = i + 1; k < q; ++k) {
      const double ri = R_(i, k), rn = R_(i + 1, k);
      R_(i, k) = c * ri + s * rn;
      R_(i + 1, k) = -s * ri + c * rn;
    }
    double* ji = J.col(i).data();
    double* jn = J.col(i + 1).data();
    for (int t = 0; t < n; ++t) {
      const double a_t = ji[t], b_t = jn[t];
      ji[t] = c * a_t + s * b_t;
      jn[t] = -s * a_t + c * b_t;
    }
  }
}

void DualActiveSetSolver::solve_equality_subproblem(const Eigen::Ref<const Eigen::VectorXd>& lb,
                                                    const Eigen::Ref<const Eigen::VectorXd>& ub,
                                                    const Eigen::Ref<const Eigen::VectorXd>& g) {
  // In y = J^-1 x the subproblem is min 0.5|y|^2 + (J'g)'y s.t. R'y1 = b_W, so
  // y1 = R^-T b_W, x = J1 y1 - J2 J2' g, and H x + g = N_W u with u = R^-1 (y1 + J1' g).
  const int n = n_, q = q_, nq = n - q;
  auto J = J_.topLeftCorner(n, n);
  auto Rq = R_.topLeftCorner(q, q);
  for (int j = 0; j < q; ++j) work_n_[j] = active_side_[j] < 0 ? lb[active_row_[j]] : -ub[active_row_[j]];
  Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(work_n_.head(q));
  x_.head(n).noalias() = J.leftCols(q) * work_n_.head(q);
  if (nq > 0) {
    work_n2_.head(nq).noalias() = J.rightCols(nq).transpose() * g;
    x_.head(n).noalias() -= J.rightCols(nq) * work_n2_.head(nq);
  }
  u_.head(q) = work_n_.head(q);
  u_.head(q).noalias() += J.leftCols(q).transpose() * g;
  Rq.triangularView<Eigen::Upper>().solveInPlace(u_.head(q));
}

int DualActiveSetSolver::most_negative_multiplier() const {
  return dual_steps::most_negative_multiplier(q_, u_.data(), u_.head(q_).lpNorm<Eigen::Infinity>(), active_row_.data(),
                                              equality_row_.data(), settings_.dual_tolerance);
}

void DualActiveSetSolver::apply_warm_start(const Eigen::Ref<const Eigen::MatrixXd>& C,
                                           const Eigen::Ref<const Eigen::VectorXd>& lb,
                                           const Eigen::Ref<const Eigen::VectorXd>& ub,
                                           const Eigen::Ref<const Eigen::VectorXd>& g, WorkingSetView warm_start,
                                           int* iterations) {
  for (int pass = 0; pass < 2; ++pass) {  // equality rows first
    for (int i = 0; i < m_ && q_ < n_; ++i) {
      const std::int8_t side = warm_start[i];
      if (!dual_steps::warm_start_row_usable(side, pass, equality_row_[i], ignored_row_[i], lb[i], ub[i])) continue;
      load_normal(C, i, side);
      compute_directions();
      if (normal_is_dependent()) continue;
      append_to_working_set(i, side, 0.0);
    }
  }
  if (q_ == 0) return;
  solve_equality_subproblem(lb, ub, g);
  for (int k = most_negative_multiplier(); k >= 0; k = most_negative_multiplier()) {
    drop_from_working_set(k);
    solve_equality_subproblem(lb, ub, g);
    ++*iterations;
  }
  multiply_C(C);
}

int DualActiveSetSolver::most_violated_row(const Eigen::Ref<const Eigen::VectorXd>& lb,
                                              const Eigen::Ref<const Eigen::VectorXd>& ub, std::int8_t* side) const {
  return dual_steps::most_violated_row(m_, cx_.data(), row_norm_.data(), lb.data(), ub.data(), working_set_.data(),
                                       ignored_row_.data(), settings_.primal_tolerance, side);
}

DualActiveSetSolver::StepKind DualActiveSetSolver::add_row(int row, std::int8_t side, double bound,
                                                           double* violation, int* iterations) {
  // Goldfarb-Idnani step 2: partial steps drop blocking rows until the full step adds `row`.
  const int n = n_;
  double u_plus = 0.0;
  *violation = 0.0;
  while (*iterations < settings_.max_iterations) {
    compute_directions();
    const int q = q_;
    const dual_steps::BlockingRow blocking =
        dual_steps::dual_ratio_test(q, u_.data(), r_.data(), active_row_.data(), equality_row_.data(), kRatioTolerance);
    const double t1 = blocking.step;
    const int block = blocking.position;
    ++*iterations;
    if (normal_is_dependent()) {
      if (block < 0) return StepKind::kInfeasible;
      u_.head(q) -= t1 * r_.head(q);  // pure dual step
      u_plus += t1;
      drop_from_working_set(block);
      continue;
    }
    const double slack = std::max(0.0, bound - normal_.head(n).dot(x_.head(n)));
    const double t2 = slack / d_.segment(q, n - q).squaredNorm();
    const double t = std::min(t1, t2);
    x_.head(n) += t * z_.head(n);
    u_.head(q) -= t * r_.head(q);
    u_plus += t;
    if (t2 <= t1) {
      append_to_working_set(row, side, u_plus);
      return StepKind::kFull;
    }
    drop_from_working_set(block);
  }
  *violation = 1.0;  // not added within the iteration budget
  return StepKind::kPartial;
}

QpStatus DualActiveSetSolver::iterate(const Eigen::Ref<const Eigen::MatrixXd>& C,
                                      const Eigen::Ref<const Eigen::VectorXd>& lb,
                                      const Eigen::Ref<const Eigen::VectorXd>& ub, int* iterations) {
  if (m_ == 0) return QpStatus::kOptimal;
  for (;;) {
    std::int8_t side = kRowInactive;
    const int p = most_violated_row(lb, ub, &side);
    if (p < 0) return QpStatus::kOptimal;
    if (*iterations >= settings_.max_iterations) return QpStatus::kIterationLimit;
    const double bound = side < 0 ? lb[p] : -ub[p];
    load_normal(C, p, side);
    double not_added = 0.0;
    const StepKind step = add_row(p, side, bound, &not_added, iterations);
    if (step == StepKind::kInfeasible) return QpStatus::kInfeasible;
    if (!x_.head(n_).allFinite()) return QpStatus::kNumericalFailure;
    multiply_C(C);
    if (not_added != 0.0) return QpStatus::kIterationLimit;
  }
}

void DualActiveSetSolver::finish(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                 const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const Eigen::Ref<const Eigen::MatrixXd>& C,
                                 const Eigen::Ref<const Eigen::VectorXd>& lb,
                                 const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
                                 Eigen::Ref<Eigen::VectorXd> lambda, QpInfo* info) {
  const int n = n_;
  if (!x_.head(n).allFinite()) {
    x_.head(n).setZero();
    info->status = QpStatus::kNumericalFailure;
  }
  evaluate(H, g, C, lb, ub, lambda, info);
  // The stopping test saw the incrementally updated iterate; the residuals recomputed from the
  // data decide. Ill-conditioned problems get a few refinement passes on the final working set,
  // and a point that still misses the tolerances is not optimal (never a silent wrong answer).
  dual_steps::refine_until_within_tolerance(
      settings_, info,
      [&] {
        x_saved_.head(n) = x_.head(n);
        u_saved_.head(q_) = u_.head(q_);
      },
      [&] {
        x_.head(n) = x_saved_.head(n);
        u_.head(q_) = u_saved_.head(q_);
      },
      [&] { refine_on_working_set(g, lb, ub); }, [&] { evaluate(H, g, C, lb, ub, lambda, info); });
  U = x_.head(n);
  info->active_constraints = q_;
}

void DualActiveSetSolver::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                   const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::MatrixXd>& C,
                                   const Eigen::Ref<const Eigen::VectorXd>& lb,
                                   const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> lambda,
                                   QpInfo* info) {
  const int n = n_, m = m_;
  lambda.setZero();
  for (int j = 0; j < q_; ++j) lambda[active_row_[j]] = active_side_[j] * u_[j];
  work_n_.head(n).noalias() = H.selfadjointView<Eigen::Lower>() * x_.head(n);  // H U
  d_.head(n).setZero();
  if (m > 0) {
    cx_.head(m).noalias() = C * x_.head(n);
    d_.head(n).noalias() = C.transpose() * lambda;  // C' lambda
  }
  info->objective = 0.5 * x_.head(n).dot(work_n_.head(n)) + g.dot(x_.head(n));
  kkt_residuals(C, g, lb, ub, x_.head(n), work_n_.head(n), cx_.head(m), d_.head(n), lambda, info);
}

void DualActiveSetSolver::refine_on_working_set(const Eigen::Ref<const Eigen::VectorXd>& g,
                                                const Eigen::Ref<const Eigen::VectorXd>& lb,
                                                const Eigen::Ref<const Eigen::VectorXd>& ub) {
  // One step of iterative refinement on the KKT system of the working set (normals N_W held at
  // their bounds, multipliers u): with the data's residuals r = -(H x + g + C'lambda) and
  // e_j = b_j - n_j'x, the correction solves H dx - N_W du = r, N_W'dx = e. With H^-1 = J J' and
  // J'N_W = [R; 0] (y = J'r): dx = J1 R^-T e + J2 y2, du = R^-1 (R^-T e - y1).
  // Uses H x (work_n_), C'lambda (d_) and C x (cx_) as evaluate() left them.
  const int n = n_, q = q_, nq = n - q;
  auto J = J_.topLeftCorner(n, n);
  auto Rq = R_.topLeftCorner(q, q);
  normal_.head(n) = -(work_n_.head(n) + g + d_.head(n));
  z_.head(n).noalias() = J.transpose() * normal_.head(n);  // y
  for (int j = 0; j < q; ++j) {
    const int row = active_row_[j];
    r_[j] = active_side_[j] < 0 ? lb[row] - cx_[row] : cx_[row] - ub[row];
  }
  Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(r_.head(q));  // R^-T e
  work_n2_.head(q) = r_.head(q) - z_.head(q);
  Rq.triangularView<Eigen::Upper>().solveInPlace(work_n2_.head(q));  // du
  work_n_.head(n).noalias() = J.leftCols(q) * r_.head(q);
  if (nq > 0) work_n_.head(n).noalias() += J.rightCols(nq) * z_.segment(q, nq);
  x_.head(n) += work_n_.head(n);
  u_.head(q) += work_n2_.head(q);
}

}  // namespace cmpc
