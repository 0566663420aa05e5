#pragma once
// The condensed QP of Sec. IV-D, eqs. (27)-(32), with the force constraints of eqs. (22)-(24)
// and the swing feet's forces eliminated (eq. 21 by elimination): the decision vector U holds,
// step after step, the forces of the feet in stance at that step only.
//
//   X = A_qp x0 + B_qp U                                   (27)
//   min 0.5 U'HU + g'U  s.t.  lb <= C U <= ub              (29)-(30)
//   H = 2 (B_qp' L B_qp + alpha I)                         (31)
//   g = 2 B_qp' L (A_qp x0 - X_ref)                        (32)
//
// B_qp is never formed. Its block (i, j) is A^(i-j) B[j]; H and g are built by the backward
// block recursion S_j = L G_j + A' S_{j+1} in O(k^2) fixed-size blocks of 13 x 3 per stance foot
// (no heap), with A applied through its ~10 nonzeros off the identity. H's lower block and its
// transpose are written together.
#include <Eigen/Core>
#include <array>

#include "cmpc/common/contact_table.hpp"
#include "cmpc/mpc/mpc_params.hpp"
#include "cmpc/qp/compressed_rows.hpp"

namespace cmpc {

/// Discrete dynamics over the horizon (Sec. IV-C): one A_d, one B_d[n] per step (all 4 feet).
struct HorizonModel {
  int horizon = 0;
  StateMat A_d = StateMat::Identity();
  std::array<InputMat, kMaxHorizon> B_d{};
};

/// Where each step's stance forces sit in U.
struct VariableLayout {
  int num_variables = 0;
  std::array<int, kMaxHorizon> offset{};                  ///< first variable of step n
  std::array<int, kMaxHorizon> num_feet{};                ///< stance feet at step n
  std::array<std::array<int, kNumLegs>, kMaxHorizon> leg{};  ///< leg of stance slot s at step n
};

/// The QP data, sized once for the largest problem (4 feet every step) and filled in place.
struct CondensedQp {
  explicit CondensedQp(int max_horizon);
  int num_variables = 0;
  int num_constraints = 0;
  Eigen::MatrixXd H;   ///< (n x n) used part, symmetric positive definite
  Eigen::VectorXd g;   ///< (n)
  Eigen::MatrixXd C;   ///< (m x n) used part; zero outside the feet's 5 x 3 diagonal blocks
  CompressedRows C_rows;  ///< the same rows compressed (m rows, 1-2 nonzeros each on level ground, 3 on a slope)
  Eigen::VectorXd lb;  ///< (m)
  Eigen::VectorXd ub;  ///< (m)
  VariableLayout layout;
};

/// Rows per stance foot: f_min <= fz <= f_max, fx - mu fz <= 0, fx + mu fz >= 0, and the same in y
/// (in the ground's frame on a slope, force_constraints).
inline constexpr int kRowsPerFoot = 5;

/// Scratch blocks of the condensing recursion.
struct CondenseWorkspace {
  std::array<InputMat, kMaxHorizon> B_compact{};  ///< stance columns of B_d[n], left-aligned
  std::array<Eigen::Matrix<double, 3 * kNumLegs, kStateDim>, kMaxHorizon> B_compact_t{};  ///< transposes
  std::array<Eigen::Matrix<double, 3 * kNumLegs, kStateDim>, kMaxHorizon> G_t{};  ///< (A^(i-j) B_compact[j])' for the current j
  std::array<StateVec, kMaxHorizon> x_free{};     ///< A^(i+1) x0
  int transition_nonzeros = 0;                    ///< nonzeros of A_d - I, listed below
  std::array<int, kStateDim * kStateDim> transition_row{};
  std::array<int, kStateDim * kStateDim> transition_col{};
  std::array<double, kStateDim * kStateDim> transition_value{};
};

/// Variable layout of U from the contact table (eq. 21 by elimination).
void condense_layout(const ContactTable& contacts, int horizon, VariableLayout& layout);

/// The stance columns of every B_d[n] (ws.B_compact, ws.B_compact_t) and the nonzeros of A_d - I
/// (ws.transition_*): what condense_hessian, condense_gradient and the stage-wise factor
/// (stagewise_factor.hpp) read. condense_hessian runs it itself.
void prepare_condense_inputs(const HorizonModel& model, const VariableLayout& layout, CondenseWorkspace& ws);

/// Eq. (31) into qp.H (lower and upper triangle), using qp.layout.
void condense_hessian(const MpcParams& params, const HorizonModel& model, CondenseWorkspace& ws,
                      CondensedQp& qp);

/// Eq. (32) into qp.g (after prepare_condense_inputs). x_ref[i] is the reference of the state after step i (i = 0..k-1).
void condense_gradient(const MpcParams& params, const HorizonModel& model, const StateVec& x0,
                       const std::array<StateVec, kMaxHorizon>& x_ref, CondenseWorkspace& ws, CondensedQp& qp);

/// Eqs. (22)-(24) for every stance foot at every step into qp.C, qp.lb, qp.ub, with the friction
/// coefficient mu of this update (params.mu, or the controller's estimate of the ground's), on
/// ground of unit normal n (world). Level ground, n = (0, 0, 1) exactly, gives the paper's rows
/// (one or two nonzeros each). Otherwise the pyramid leans with the ground: with the tangents
///   t1 = (e_x - (e_x . n) n) / |...|,   t2 = n x t1,
/// the rows are f_min <= n . f <= f_max, (t1 - mu n) . f <= 0 <= (t1 + mu n) . f and the same
/// with t2 (three nonzeros each): the same pyramid in the ground's frame.
void force_constraints(const MpcParams& params, double mu, CondensedQp& qp,
                       const Vec3& ground_normal_world = Vec3::UnitZ());

/// All of the above: the whole condensed QP of one MPC update, with friction params.mu
/// (ConvexMpc::update runs the stages itself: the stage-wise form, the update's friction).
void condense(const MpcParams& params, const HorizonModel& model, const ContactTable& contacts,
              const StateVec& x0, const std::array<StateVec, kMaxHorizon>& x_ref, CondenseWorkspace& ws,
              CondensedQp& qp);

/// Eq. (27) step by step: the predicted states X[i] (after step i) for the forces U.
void predict_states(const HorizonModel& model, const VariableLayout& layout, const StateVec& x0,
                    const Eigen::Ref<const Eigen::VectorXd>& U, std::array<StateVec, kMaxHorizon>& X);

}  // namespace cmpc
