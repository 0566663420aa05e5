#include "cmpc/mpc/condense.hpp"

#include <limits>

namespace cmpc {

namespace {
using Block12 = Eigen::Matrix<double, 3 * kNumLegs, 3 * kNumLegs>;
}

CondensedQp::CondensedQp(int max_horizon) {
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

// Copies the stance columns of B_d[n] to the left of ws.B_compact[n], zeros the rest.
void compact_inputs(const HorizonModel& model, const VariableLayout& layout, CondenseWorkspace& ws) {
  for (int n = 0; n < model.horizon; ++n) {
    InputMat& bc = ws.B_compact[n];
    bc.setZero();
    for (int s = 0; s < layout.num_feet[n]; ++s)
      bc.middleCols<3>(3 * s) = model.B_d[n].middleCols<3>(3 * layout.leg[n][s]);
  }
}

}  // namespace

void condense_hessian(const MpcParams& params, const HorizonModel& model, CondenseWorkspace& ws,
                      CondensedQp& qp) {
  const VariableLayout& layout = qp.layout;
  const int k = model.horizon;
  const int n = layout.num_variables;
  compact_inputs(model, layout, ws);
  const auto L = params.weights.asDiagonal();
  const StateMat At = model.A_d.transpose();
  InputMat S;
  for (int j = 0; j < k; ++j) {  // column block j of H: forces of step j
    const int cols = 3 * layout.num_feet[j];
    if (cols == 0) continue;
    // Forward: G_i = A^(i-j) B_j for i = j..k-1.
    ws.G[j] = ws.B_compact[j];
    for (int i = j + 1; i < k; ++i) ws.G[i].noalias() = model.A_d * ws.G[i - 1];
    // Backward: S_i = L G_i + A' S_{i+1}; H(i, j) = 2 B_i' S_i for i >= j.
    S.noalias() = L * ws.G[k - 1];
    for (int i = k - 1; i >= j; --i) {
      if (i < k - 1) {
        InputMat next;
        next.noalias() = At * S;
        S.noalias() = L * ws.G[i];
        S += next;
      }
      const int rows = 3 * layout.num_feet[i];
      if (rows == 0) continue;
      Block12 h;
      h.noalias() = 2.0 * ws.B_compact[i].transpose() * S;
      qp.H.block(layout.offset[i], layout.offset[j], rows, cols) = h.topLeftCorner(rows, cols);
      if (i != j)
        qp.H.block(layout.offset[j], layout.offset[i], cols, rows) = h.topLeftCorner(rows, cols).transpose();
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
    x = model.A_d * x;
    ws.x_free[i] = x;
  }
  StateVec s = StateVec::Zero();
  for (int i = k - 1; i >= 0; --i) {
    const StateVec e = ws.x_free[i] - x_ref[i];
    const StateVec s_next = model.A_d.transpose() * s;
    s = params.weights.cwiseProduct(e) + s_next;
    const int rows = 3 * layout.num_feet[i];
    if (rows == 0) continue;
    const Eigen::Matrix<double, 3 * kNumLegs, 1> gi = 2.0 * ws.B_compact[i].transpose() * s;
    qp.g.segment(layout.offset[i], rows) = gi.head(rows);
  }
}

void force_constraints(const MpcParams& params, CondensedQp& qp) {
  const int n = qp.layout.num_variables;
  const int m = kRowsPerFoot * n / 3;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  qp.C.topLeftCorner(m, n).setZero();
  for (int foot = 0; foot < n / 3; ++foot) {
    const int r = kRowsPerFoot * foot, c = 3 * foot;
    qp.C(r, c + 2) = 1.0;  // f_min <= fz <= f_max            (22)
    qp.lb[r] = params.f_min_N;
    qp.ub[r] = params.f_max_N;
    for (int axis = 0; axis < 2; ++axis) {  // -mu fz <= f_x,y <= mu fz   (23)-(24)
      const int ra = r + 1 + 2 * axis;
      qp.C(ra, c + axis) = 1.0;
      qp.C(ra, c + 2) = -params.mu;
      qp.lb[ra] = -kInf;
      qp.ub[ra] = 0.0;
      qp.C(ra + 1, c + axis) = 1.0;
      qp.C(ra + 1, c + 2) = params.mu;
      qp.lb[ra + 1] = 0.0;
      qp.ub[ra + 1] = kInf;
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
  force_constraints(params, qp);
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
