#include "cmpc/mpc/condense.hpp"

#include <limits>
#include <type_traits>

#include "cmpc/math/rotation.hpp"

namespace cmpc {


CondensedQp::CondensedQp(int max_horizon)
    : C_rows(kRowsPerFoot * kNumLegs * max_horizon, 3 * kRowsPerFoot * kNumLegs * max_horizon) {
  const int n_max = 3 * kNumLegs * max_horizon;
  const int m_max = kRowsPerFoot * kNumLegs * max_horizon;
  H.setZero(n_max, n_max);
  g.setZero(n_max);
  C.setZero(m_max, n_max);
  lb.setZero(m_max);
  ub.setZero(m_max);
}

void condense_layout(const ContactTable& contacts, int horizon, VariableLayout& layout) {
  int offset = 0;
  for (int n = 0; n < horizon; ++n) {
    layout.offset[n] = offset;
    int feet = 0;
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (contacts[n][leg]) layout.leg[n][feet++] = leg;
    layout.num_feet[n] = feet;
    offset += 3 * feet;
  }
  layout.num_variables = offset;
}

namespace {

// Copies the stance columns of B_d[n] to the left of ws.B_compact[n] (zeros the rest) and their
// transpose to ws.B_compact_t[n].
void compact_inputs(const HorizonModel& model, const VariableLayout& layout, CondenseWorkspace& ws) {
  for (int n = 0; n < model.horizon; ++n) {
    InputMat& bc = ws.B_compact[n];
    bc.setZero();
    for (int s = 0; s < layout.num_feet[n]; ++s)
      bc.middleCols<3>(3 * s) = model.B_d[n].middleCols<3>(3 * layout.leg[n][s]);
    ws.B_compact_t[n] = bc.transpose();
  }
}

// The nonzeros of A_d - I (for the SRBD model: the yaw rotation block, dt on p <- v, the gravity
// entries; about 10 of 169), so that A G = G + (A - I) G costs O(nonzeros) per column.
void transition_nonzeros(const StateMat& A_d, CondenseWorkspace& ws) {
  ws.transition_nonzeros = 0;
  for (int c = 0; c < kStateDim; ++c)
    for (int r = 0; r < kStateDim; ++r) {
      const double v = A_d(r, c) - (r == c ? 1.0 : 0.0);
      if (v == 0.0) continue;
      const int t = ws.transition_nonzeros++;
      ws.transition_row[t] = r;
      ws.transition_col[t] = c;
      ws.transition_value[t] = v;
    }
}

// H(i, j) for one column block j with FJ stance feet (3 FJ columns), every i >= j:
//   G_i = A^(i-j) B_j (forward), W_i = 2 L G_i + A' W_{i+1} (backward), H(i, j) = B_i' W_i,
// with the sparse A - I. G and W are held transposed (3FJ x 13): a state row is then a
// contiguous column, so the sparse updates are short vector operations. Writes the block and
// its transpose.
template <int FJ>
void hessian_column(const MpcParams& params, const HorizonModel& model, int j, CondenseWorkspace& ws,
                    CondensedQp& qp) {
  using BlockT = Eigen::Matrix<double, 3 * FJ, kStateDim>;
  const VariableLayout& layout = qp.layout;
  const int k = model.horizon, nz = ws.transition_nonzeros;
  const int* tr = ws.transition_row.data();
  const int* tc = ws.transition_col.data();
  const double* tv = ws.transition_value.data();
  const Eigen::Matrix<double, 1, kStateDim> two_l = 2.0 * params.weights.transpose();
  auto Gt = [&](int i) { return ws.G_t[i].topRows<3 * FJ>(); };
  Gt(j) = ws.B_compact_t[j].topRows<3 * FJ>();
  for (int i = j + 1; i < k; ++i) {  // G_i = G_{i-1} + (A - I) G_{i-1}
    Gt(i) = Gt(i - 1);
    for (int t = 0; t < nz; ++t) Gt(i).col(tr[t]) += tv[t] * Gt(i - 1).col(tc[t]);
  }
  BlockT Wt = Gt(k - 1) * two_l.asDiagonal();
  BlockT T;
  for (int i = k - 1; i >= j; --i) {
    if (i < k - 1) {  // W = 2 L G_i + W + (A - I)' W
      T = Wt;
      Wt.noalias() += Gt(i) * two_l.asDiagonal();
      for (int t = 0; t < nz; ++t) Wt.col(tc[t]) += tv[t] * T.col(tr[t]);
    }
    const int fi = layout.num_feet[i];
    if (fi == 0) continue;
    const int ri = layout.offset[i], cj = layout.offset[j];
    auto write = [&](const auto& h) {
      constexpr int kRowsI = std::decay_t<decltype(h)>::RowsAtCompileTime;
      qp.H.block<kRowsI, 3 * FJ>(ri, cj) = h;
      if (i != j) qp.H.block<3 * FJ, kRowsI>(cj, ri) = h.transpose();
    };
    const auto W = Wt.transpose();
    switch (fi) {
      case 1: write(Eigen::Matrix<double, 3, 3 * FJ>(ws.B_compact_t[i].topRows<3>().lazyProduct(W))); break;
      case 2: write(Eigen::Matrix<double, 6, 3 * FJ>(ws.B_compact_t[i].topRows<6>().lazyProduct(W))); break;
      case 3: write(Eigen::Matrix<double, 9, 3 * FJ>(ws.B_compact_t[i].topRows<9>().lazyProduct(W))); break;
      default: write(Eigen::Matrix<double, 12, 3 * FJ>(ws.B_compact_t[i].topRows<12>().lazyProduct(W))); break;
    }
  }
}

}  // namespace

void prepare_condense_inputs(const HorizonModel& model, const VariableLayout& layout, CondenseWorkspace& ws) {
  compact_inputs(model, layout, ws);
  transition_nonzeros(model.A_d, ws);
}

void condense_hessian(const MpcParams& params, const HorizonModel& model, CondenseWorkspace& ws,
                      CondensedQp& qp) {
  const VariableLayout& layout = qp.layout;
  const int k = model.horizon;
  const int n = layout.num_variables;
  prepare_condense_inputs(model, layout, ws);
  for (int j = 0; j < k; ++j) {  // column block j of H: forces of step j
    switch (layout.num_feet[j]) {
      case 0: break;
      case 1: hessian_column<1>(params, model, j, ws, qp); break;
      case 2: hessian_column<2>(params, model, j, ws, qp); break;
      case 3: hessian_column<3>(params, model, j, ws, qp); break;
      default: hessian_column<4>(params, model, j, ws, qp); break;
    }
  }
  qp.H.topLeftCorner(n, n).diagonal().array() += 2.0 * params.alpha;
  qp.num_variables = n;
}

void condense_gradient(const MpcParams& params, const HorizonModel& model, const StateVec& x0,
                       const std::array<StateVec, kMaxHorizon>& x_ref, CondenseWorkspace& ws, CondensedQp& qp) {
  const VariableLayout& layout = qp.layout;
  const int k = model.horizon;
  // Free response A^(i+1) x0, and s_i = L e_i + A' s_{i+1} with e_i = x_free_i - x_ref_i.
  StateVec x = x0;
  for (int i = 0; i < k; ++i) {
    x = model.A_d.lazyProduct(x).eval();
    ws.x_free[i] = x;
  }
  StateVec s = StateVec::Zero();
  for (int i = k - 1; i >= 0; --i) {
    const StateVec e = ws.x_free[i] - x_ref[i];
    const StateVec s_next = model.A_d.transpose().lazyProduct(s);
    s = params.weights.cwiseProduct(e) + s_next;
    const int rows = 3 * layout.num_feet[i];
    if (rows == 0) continue;
    const Eigen::Matrix<double, 3 * kNumLegs, 1> gi = 2.0 * ws.B_compact_t[i].lazyProduct(s);
    qp.g.segment(layout.offset[i], rows) = gi.head(rows);
  }
}

void force_constraints(const MpcParams& params, double mu, CondensedQp& qp, const Vec3& normal) {
  // C is block diagonal, one 5 x 3 block per stance foot: only the blocks are written, the
  // rest of C stays zero from construction.
  const int n = qp.layout.num_variables;
  const int m = kRowsPerFoot * n / 3;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const bool level = normal.x() == 0.0 && normal.y() == 0.0;
  const Mat3 frame = level ? Mat3::Identity() : ground_frame(normal);  // rows t1, t2, n
  qp.C_rows.clear(n);
  for (int foot = 0; foot < n / 3; ++foot) {
    const int r = kRowsPerFoot * foot, c = 3 * foot;
    auto block = qp.C.block<kRowsPerFoot, 3>(r, c);
    block.setZero();
    qp.lb[r] = params.f_min_N;  // f_min <= n . f <= f_max            (22)
    qp.ub[r] = params.f_max_N;
    for (int axis = 0; axis < 2; ++axis) {  // -mu n . f <= t . f <= mu n . f   (23)-(24)
      const int ra = 1 + 2 * axis;
      qp.lb[r + ra] = -kInf;
      qp.ub[r + ra] = 0.0;
      qp.lb[r + ra + 1] = 0.0;
      qp.ub[r + ra + 1] = kInf;
    }
    if (level) {
      block(0, 2) = 1.0;
      qp.C_rows.begin_row();
      qp.C_rows.add(c + 2, 1.0);
      for (int axis = 0; axis < 2; ++axis) {
        const int ra = 1 + 2 * axis;
        block(ra, axis) = 1.0;
        block(ra, 2) = -mu;
        block(ra + 1, axis) = 1.0;
        block(ra + 1, 2) = mu;
        qp.C_rows.begin_row();
        qp.C_rows.add(c + axis, 1.0);
        qp.C_rows.add(c + 2, -mu);
        qp.C_rows.begin_row();
        qp.C_rows.add(c + axis, 1.0);
        qp.C_rows.add(c + 2, mu);
      }
      continue;
    }
    block.row(0) = frame.row(2);
    for (int axis = 0; axis < 2; ++axis) {
      const int ra = 1 + 2 * axis;
      block.row(ra) = frame.row(axis) - mu * frame.row(2);
      block.row(ra + 1) = frame.row(axis) + mu * frame.row(2);
    }
    for (int row = 0; row < kRowsPerFoot; ++row) {
      qp.C_rows.begin_row();
      for (int k = 0; k < 3; ++k) qp.C_rows.add(c + k, block(row, k));
    }
  }
  qp.num_constraints = m;
}

void condense(const MpcParams& params, const HorizonModel& model, const ContactTable& contacts,
              const StateVec& x0, const std::array<StateVec, kMaxHorizon>& x_ref, CondenseWorkspace& ws,
              CondensedQp& qp) {
  condense_layout(contacts, model.horizon, qp.layout);
  condense_hessian(params, model, ws, qp);
  condense_gradient(params, model, x0, x_ref, ws, qp);
  force_constraints(params, params.mu, qp);
}

void predict_states(const HorizonModel& model, const VariableLayout& layout, const StateVec& x0,
                    const Eigen::Ref<const Eigen::VectorXd>& U, std::array<StateVec, kMaxHorizon>& X) {
  StateVec x = x0;
  for (int i = 0; i < model.horizon; ++i) {
    StateVec next = model.A_d * x;
    for (int s = 0; s < layout.num_feet[i]; ++s)
      next.noalias() += model.B_d[i].middleCols<3>(3 * layout.leg[i][s]) * U.segment<3>(layout.offset[i] + 3 * s);
    X[i] = next;
    x = next;
  }
}

}  // namespace cmpc
