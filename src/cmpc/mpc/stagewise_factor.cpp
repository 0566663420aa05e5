#include "cmpc/mpc/stagewise_factor.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

StateVec StagewiseFactor::apply_A(const StateVec& x) const {
  StateVec y = x;  // A x = x + (A - I) x
  const CondenseWorkspace& ws = *ws_;
  for (int t = 0; t < ws.transition_nonzeros; ++t)
    y[ws.transition_row[t]] += ws.transition_value[t] * x[ws.transition_col[t]];
  return y;
}

StateVec StagewiseFactor::apply_At(const StateVec& x) const {
  StateVec y = x;  // A'x = x + (A - I)'x
  const CondenseWorkspace& ws = *ws_;
  for (int t = 0; t < ws.transition_nonzeros; ++t)
    y[ws.transition_col[t]] += ws.transition_value[t] * x[ws.transition_row[t]];
  return y;
}

template <int F>
bool StagewiseFactor::factor_step(int i, StateMat& P) {
  // (R1)-(R2): Y = P B, D = R + B'Y = L L', Z = Y L^-T; leaves S = P - Z Z' in P.
  constexpr int nf = 3 * F;
  using Block = Eigen::Matrix<double, kStateDim, nf>;
  using Square = Eigen::Matrix<double, nf, nf>;
  const auto B = ws_->B_compact[i].template leftCols<nf>();
  Block Y;
  Y.noalias() = P.template selfadjointView<Eigen::Lower>() * B;
  Square D;
  D.noalias() = B.transpose() * Y;
  D.diagonal().array() += r_;
  const Eigen::LLT<Square> llt(D);
  if (llt.info() != Eigen::Success) return false;
  const Square L = llt.matrixL();
  const double min_pivot = L.diagonal().minCoeff();
  if (!(min_pivot * min_pivot >= kPositiveDefiniteTolerance * D.diagonal().maxCoeff())) return false;
  L.template triangularView<Eigen::Lower>().transpose().template solveInPlace<Eigen::OnTheRight>(Y);  // Z = Y L^-T
  L_[i].template topLeftCorner<nf, nf>() = L;
  Z_[i].template leftCols<nf>() = Y;
  P.template triangularView<Eigen::Lower>() -= Y * Y.transpose();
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
  q_ = 2.0 * params.weights;
  for (int i = 0; i < k_; ++i)
    for (int c = 0; c < 3 * layout.num_feet[i]; ++c) step_of_column_[layout.offset[i] + c] = i;
  // P is kept in its lower triangle; P_k = Q.
  StateMat P = q_.asDiagonal();
  StateMat T;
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
    // A'T row by row, on the full symmetric S.
    P.template triangularView<Eigen::StrictlyUpper>() = P.transpose();
    T = P;
    for (int t = 0; t < ws.transition_nonzeros; ++t)
      T.col(ws.transition_col[t]) += ws.transition_value[t] * P.col(ws.transition_row[t]);
    P = T;
    for (int t = 0; t < ws.transition_nonzeros; ++t)
      P.row(ws.transition_col[t]) += ws.transition_value[t] * T.row(ws.transition_row[t]);
    P.diagonal() += q_;
  }
  return true;
}

template <int F>
void StagewiseFactor::upper_step(int i, Eigen::Ref<Eigen::VectorXd> v, StateVec& x) const {
  // (S1): u_i = L_i^-T (w_i - Z_i' A x_i), x_{i+1} = A x_i + B_i u_i
  constexpr int nf = 3 * F;
  const int off = layout_->offset[i];
  const StateVec ax = apply_A(x);
  Eigen::Matrix<double, nf, 1> t = v.segment<nf>(off);
  t.noalias() -= Z_[i].template leftCols<nf>().transpose() * ax;
  L_[i].template topLeftCorner<nf, nf>().template triangularView<Eigen::Lower>().transpose().solveInPlace(t);
  v.segment<nf>(off) = t;
  x = ax;
  x.noalias() += ws_->B_compact[i].template leftCols<nf>() * t;
}

template <int F>
void StagewiseFactor::lower_step(int i, Eigen::Ref<Eigen::VectorXd> v, StateVec& lambda) const {
  // (S2): t_i = L_i^-1 (a_i + B_i' lambda_{i+1}), lambda_i = A'(lambda_{i+1} - Z_i t_i)
  constexpr int nf = 3 * F;
  const int off = layout_->offset[i];
  Eigen::Matrix<double, nf, 1> t = v.segment<nf>(off);
  t.noalias() += ws_->B_compact_t[i].template topRows<nf>() * lambda;
  L_[i].template topLeftCorner<nf, nf>().template triangularView<Eigen::Lower>().solveInPlace(t);
  v.segment<nf>(off) = t;
  lambda.noalias() -= Z_[i].template leftCols<nf>() * t;
  lambda = apply_At(lambda);
}

IndexRange StagewiseFactor::lower_solve(Eigen::Ref<Eigen::VectorXd> v, IndexRange nonzero) {
  const int last = step_of_column_[nonzero.end - 1];
  StateVec lambda = StateVec::Zero();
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
  StateVec x = StateVec::Zero();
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
  StateVec s = StateVec::Zero();
  for (int i = 0; i < k_; ++i) {
    s = apply_A(s);
    const int rows = 3 * layout.num_feet[i];
    if (rows > 0) s.noalias() += ws.B_compact[i].leftCols(rows) * x.segment(layout.offset[i], rows);
    states_[i] = s;
  }
  StateVec mu = StateVec::Zero();
  for (int i = k_ - 1; i >= 0; --i) {
    mu = apply_At(mu);
    mu += q_.cwiseProduct(states_[i]);
    const int rows = 3 * layout.num_feet[i];
    if (rows == 0) continue;
    out.segment(layout.offset[i], rows).noalias() = ws.B_compact_t[i].topRows(rows) * mu;
    out.segment(layout.offset[i], rows) += r_ * x.segment(layout.offset[i], rows);
  }
}

}  // namespace cmpc
