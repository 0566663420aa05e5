#include "cmpc/mpc/stagewise_factor.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

StagewiseFactor::DynVec StagewiseFactor::apply_A(const DynVec& x) const {
  DynVec y = x;  // A x = x + (A - I) x
  for (int t = 0; t < nz_; ++t) y[a_row_[t]] += a_value_[t] * x[a_col_[t]];
  return y;
}

StagewiseFactor::DynVec StagewiseFactor::apply_At(const DynVec& x) const {
  DynVec y = x;  // A'x = x + (A - I)'x
  for (int t = 0; t < nz_; ++t) y[a_col_[t]] += a_value_[t] * x[a_row_[t]];
  return y;
}

template <int F>
bool StagewiseFactor::factor_step(int i, DynMat& P) {
  // (R1)-(R2): Y = P B, D = R + B'Y = L L', Z = Y L^-T; leaves S = P - Z Z' in P. Fixed-size
  // lazy products (Eigen sends 12 x 12 x 3f products to its blocked GEMM otherwise).
  constexpr int nf = 3 * F;
  using Block = Eigen::Matrix<double, kDyn, nf>;
  using Square = Eigen::Matrix<double, nf, nf>;
  const auto B = ws_->B_compact[i].template topLeftCorner<kDyn, nf>();
  Block Y = P.lazyProduct(B);
  Square D = B.transpose().lazyProduct(Y);
  D.diagonal().array() += r_;
  const Eigen::LLT<Square> llt(D);
  if (llt.info() != Eigen::Success) return false;
  const Square L = llt.matrixL();
  const double min_pivot = L.diagonal().minCoeff();
  if (!(min_pivot * min_pivot >= kPositiveDefiniteTolerance * D.diagonal().maxCoeff())) return false;
  L.template triangularView<Eigen::Lower>().transpose().template solveInPlace<Eigen::OnTheRight>(Y);  // Z = Y L^-T
  L_[i].template topLeftCorner<nf, nf>() = L;
  Z_[i].template leftCols<nf>() = Y;
  P -= Y.lazyProduct(Y.transpose());
  return true;
}

bool StagewiseFactor::factorize(const MpcParams& params, const HorizonModel& model, const VariableLayout& layout,
                                const CondenseWorkspace& ws) {
  model_ = &model;
  layout_ = &layout;
  ws_ = &ws;
  k_ = model.horizon;
  n_ = layout.num_variables;
  r_ = 2.0 * params.alpha;
  q_ = 2.0 * params.weights.head<kDyn>();
  nz_ = 0;  // A - I without the gravity column (the gravity state is zero here)
  for (int t = 0; t < ws.transition_nonzeros; ++t) {
    if (ws.transition_row[t] >= kDyn || ws.transition_col[t] >= kDyn) continue;
    a_row_[nz_] = ws.transition_row[t];
    a_col_[nz_] = ws.transition_col[t];
    a_value_[nz_] = ws.transition_value[t];
    ++nz_;
  }
  for (int i = 0; i < k_; ++i)
    for (int c = 0; c < 3 * layout.num_feet[i]; ++c) step_of_column_[layout.offset[i] + c] = i;
  DynMat P = q_.asDiagonal();  // P_k = Q
  DynMat T;
  for (int i = k_ - 1; i >= 0; --i) {
    bool ok = true;
    switch (layout.num_feet[i]) {
      case 0: break;
      case 1: ok = factor_step<1>(i, P); break;
      case 2: ok = factor_step<2>(i, P); break;
      case 3: ok = factor_step<3>(i, P); break;
      default: ok = factor_step<4>(i, P); break;
    }
    if (!ok) return false;
    if (i == 0) break;
    // (R3): P = Q + A' S A with A = I + N, N's nonzeros listed: T = S A column by column, then
    // A'T row by row.
    T = P;
    for (int t = 0; t < nz_; ++t) T.col(a_col_[t]) += a_value_[t] * P.col(a_row_[t]);
    P = T;
    for (int t = 0; t < nz_; ++t) P.row(a_col_[t]) += a_value_[t] * T.row(a_row_[t]);
    P.diagonal() += q_;
  }
  return true;
}

template <int F>
void StagewiseFactor::upper_step(int i, Eigen::Ref<Eigen::VectorXd> v, DynVec& x) const {
  // (S1): u_i = L_i^-T (w_i - Z_i' A x_i), x_{i+1} = A x_i + B_i u_i
  constexpr int nf = 3 * F;
  const int off = layout_->offset[i];
  const DynVec ax = apply_A(x);
  Eigen::Matrix<double, nf, 1> t = v.segment<nf>(off);
  t -= Z_[i].template leftCols<nf>().transpose().lazyProduct(ax);
  L_[i].template topLeftCorner<nf, nf>().template triangularView<Eigen::Lower>().transpose().solveInPlace(t);
  v.segment<nf>(off) = t;
  x = ax + ws_->B_compact[i].template topLeftCorner<kDyn, nf>().lazyProduct(t);
}

template <int F>
void StagewiseFactor::lower_step(int i, Eigen::Ref<Eigen::VectorXd> v, DynVec& lambda) const {
  // (S2): t_i = L_i^-1 (a_i + B_i' lambda_{i+1}), lambda_i = A'(lambda_{i+1} - Z_i t_i)
  constexpr int nf = 3 * F;
  const int off = layout_->offset[i];
  Eigen::Matrix<double, nf, 1> t = v.segment<nf>(off);
  t += ws_->B_compact[i].template topLeftCorner<kDyn, nf>().transpose().lazyProduct(lambda);
  L_[i].template topLeftCorner<nf, nf>().template triangularView<Eigen::Lower>().solveInPlace(t);
  v.segment<nf>(off) = t;
  lambda -= Z_[i].template leftCols<nf>().lazyProduct(t);
  lambda = apply_At(lambda);
}

IndexRange StagewiseFactor::lower_solve(Eigen::Ref<Eigen::VectorXd> v, IndexRange nonzero) {
  const int last = step_of_column_[nonzero.end - 1];
  DynVec lambda = DynVec::Zero();
  for (int i = last; i >= 0; --i) {
    switch (layout_->num_feet[i]) {
      case 0: lambda = apply_At(lambda); break;
      case 1: lower_step<1>(i, v, lambda); break;
      case 2: lower_step<2>(i, v, lambda); break;
      case 3: lower_step<3>(i, v, lambda); break;
      default: lower_step<4>(i, v, lambda); break;
    }
  }
  return {0, layout_->offset[last] + 3 * layout_->num_feet[last]};
}

void StagewiseFactor::upper_solve(Eigen::Ref<Eigen::VectorXd> v) {
  DynVec x = DynVec::Zero();
  for (int i = 0; i < k_; ++i) {
    switch (layout_->num_feet[i]) {
      case 0: x = apply_A(x); break;
      case 1: upper_step<1>(i, v, x); break;
      case 2: upper_step<2>(i, v, x); break;
      case 3: upper_step<3>(i, v, x); break;
      default: upper_step<4>(i, v, x); break;
    }
  }
}

void StagewiseFactor::multiply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) {
  // (S3) with the forces x: the states forward by (27), the costate backward.
  const VariableLayout& layout = *layout_;
  const CondenseWorkspace& ws = *ws_;
  DynVec s = DynVec::Zero();
  for (int i = 0; i < k_; ++i) {
    s = apply_A(s);
    const int rows = 3 * layout.num_feet[i];
    if (rows > 0) s.noalias() += ws.B_compact[i].topRows<kDyn>().leftCols(rows) * x.segment(layout.offset[i], rows);
    states_[i] = s;
  }
  DynVec mu = DynVec::Zero();
  for (int i = k_ - 1; i >= 0; --i) {
    mu = apply_At(mu);
    mu += q_.cwiseProduct(states_[i]);
    const int rows = 3 * layout.num_feet[i];
    if (rows == 0) continue;
    out.segment(layout.offset[i], rows).noalias() = ws.B_compact[i].topRows<kDyn>().leftCols(rows).transpose() * mu;
    out.segment(layout.offset[i], rows) += r_ * x.segment(layout.offset[i], rows);
  }
}

}  // namespace cmpc
