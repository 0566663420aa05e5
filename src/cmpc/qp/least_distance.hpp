#pragma once
// Dense dual active-set QP solver in least-distance form (the MPC's default solver).
//
// The method is Goldfarb & Idnani's dual method (Math. Programming 27, 1983), carried out in the
// least-distance coordinates of Arnström, Bemporad & Axehill, "A dual active-set solver for
// embedded quadratic programming using recursive LDL' updates", IEEE TAC 67 (2022) (DAQP):
// with H = L L' (Cholesky) and x0 = -H^-1 g the unconstrained minimiser,
//   u = L'(U - x0),   0.5 U'HU + g'U = 0.5 |u|^2 + const,   a_i U >= b_i  <=>  m_i u >= b_i - a_i x0,
// where m_i = L^-1 a_i. A row's m_i is computed only when the row enters the working set W
// (one triangular solve that starts at the row's first nonzero column), and W is represented by
// the columns M_W = [m_i] and the Cholesky factor of their Gram matrix, M_W'M_W = R R' (|W| x |W|).
// So the setup is one Cholesky of H and two triangular solves: no explicit L^-T, no n x n basis.
// Per iteration O(n^2 / 2 + |W| n) flops; the violation check is O(nnz(C)).
// The factor is reached only through HessianFactor (hessian_factor.hpp: L^-1 v, L^-T v, H x):
// given H, the solver factorises it densely (DenseCholeskyFactor); the MPC's long horizons pass
// the stage-wise Riccati factor instead (src/cmpc/mpc/stagewise_factor.hpp), whose products
// cost O(k) and whose L^-1 a_i for a force row of step j is nonzero in steps 0..j only.
//
// Problem form and multiplier convention: qp_types.hpp (lb <= C U <= ub, two-sided rows native,
// a violated row enters at the side it violates, equality rows are never dropped).
// Degeneracy: a row with |z| <= dependence_tolerance |m_i| (z: the part of m_i orthogonal to
// M_W) triggers a pure dual step that drops a blocking row; without one the QP is infeasible.
// Accuracy: the result's residuals are recomputed from the data (H, C), not from the factors.
// When they miss the tolerances (cond(H) ~ 1e9, rows scaled over 1e+-6: the iterate
// x0 + L^-T u inherits the rounding of x0 = -H^-1 g), up to three passes of iterative refinement
// on the final working set's KKT system recover the accuracy, with the factors at hand; a point
// that still misses them is reported as kNumericalFailure, with its residuals.
// Warm start: as DualActiveSetSolver (the given rows are added first, dependent rows skipped,
// then rows with wrong-sign multipliers dropped), so the result equals the cold-start solution.
//
// C is taken either dense (compressed internally, O(mn)) or already row-compressed
// (CompressedRowsView, e.g. the MPC's friction rows with 1-2 nonzeros each), in which case
// nothing in a solve is O(mn). A solver built with ConstraintInput::kCompressed takes the
// compressed form only and reserves no m x n storage for a dense C.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "cmpc/qp/compressed_rows.hpp"
#include "cmpc/qp/hessian_factor.hpp"
#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

/// The forms of C a LeastDistanceSolver accepts, and so the storage it reserves for C.
enum class ConstraintInput {
  kDenseOrCompressed,  ///< both solve() forms: reserves a compressed copy of the largest dense C (m n nonzeros)
  kCompressed,         ///< the CompressedRowsView form only (the MPC's): reserves nothing for C; a
                       ///< dense C with rows is refused (kInvalidInput)
};

class LeastDistanceSolver {
 public:
  /// Preallocates every buffer for problems up to max_variables x max_constraints (for a dense C
  /// only when `input` accepts one).
  LeastDistanceSolver(int max_variables, int max_constraints, const QpSettings& settings = {},
                      ConstraintInput input = ConstraintInput::kDenseOrCompressed);

  /// Solves the QP. Allocation free; reads the lower triangle of H only.
  /// \param H n x n symmetric positive definite, g n, C m x n (m may be 0), lb/ub m.
  /// \param[out] U n: the minimiser (the last iterate when not optimal; always finite).
  /// \param[out] lambda m: multipliers, H U + g + C'lambda = 0 (sign convention of qp_types.hpp).
  /// \param warm_start empty, or m entries kRowAtLower/kRowInactive/kRowAtUpper.
  /// \return as DualActiveSetSolver::solve.
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
               Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start = {});
  /// Same, without the multipliers output.
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
               WorkingSetView warm_start = {});
  /// Same with C row-compressed (C.cols must equal n; C.rows is m). Nothing here is O(mn).
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const CompressedRowsView& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
               Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start = {});

  /// Same with H given by a factor the caller has already factorised (e.g. the MPC's stage-wise
  /// Riccati factor, src/cmpc/mpc/stagewise_factor.hpp): n = factor.size(). The solver applies
  /// only L^-1, L^-T and H x through it (hessian_factor.hpp); the factor must stay valid (and
  /// unchanged) for the call. Allocation free when the factor's products are.
  QpInfo solve(HessianFactor& factor, const Eigen::Ref<const Eigen::VectorXd>& g, const CompressedRowsView& C,
               const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
               Eigen::Ref<Eigen::VectorXd> U, Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start = {});

  /// Working set of the last solve (m entries), e.g. to warm start the next one.
  WorkingSetView working_set() const { return {working_set_.data(), static_cast<std::size_t>(m_)}; }

  QpSettings& settings() { return settings_; }
  const QpSettings& settings() const { return settings_; }
  int max_variables() const { return max_n_; }
  int max_constraints() const { return max_m_; }

 private:
  enum class StepKind { kFull, kInfeasible, kBudget };

  // checks sizes and finiteness (not H's) and takes the rows; false: kInvalidInput
  bool accept_problem(Eigen::Index n, const Eigen::Ref<const Eigen::VectorXd>& g, const CompressedRowsView& C,
                      const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                      Eigen::Index U_size, Eigen::Index lambda_size, WorkingSetView warm_start);
  // the method, with H = L L' given by a factorised `factor`
  QpInfo run(HessianFactor& factor, const Eigen::Ref<const Eigen::VectorXd>& g,
             const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
             Eigen::Ref<Eigen::VectorXd> U, Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start);
  QpStatus prepare(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::VectorXd>& lb,
                   const Eigen::Ref<const Eigen::VectorXd>& ub);
  void load_row(int row, std::int8_t side, const Eigen::Ref<const Eigen::VectorXd>& lb,
                const Eigen::Ref<const Eigen::VectorXd>& ub);
  void compute_directions();
  bool candidate_is_dependent() const;
  void append_candidate(double multiplier);
  void drop(int position);
  void update_primal();  // x = x0 + L^-T u, cx = C x
  void solve_equality_subproblem();
  int most_negative_multiplier() const;
  void apply_warm_start(const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                        WorkingSetView warm_start, int* iterations);
  int most_violated_row(const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                        std::int8_t* side) const;
  StepKind add_candidate(int* iterations);
  QpStatus iterate(const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                   int* iterations);
  void finish(const Eigen::Ref<const Eigen::VectorXd>& g,
              const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
              Eigen::Ref<Eigen::VectorXd> U, Eigen::Ref<Eigen::VectorXd> lambda, QpInfo* info);
  // lambda, objective and residuals of x_ from the data (leaves H x, C'lambda, C x in work_, work2_, cx_)
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& g,
                const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                Eigen::Ref<Eigen::VectorXd> lambda, QpInfo* info);
  void refine_on_working_set(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::VectorXd>& lb,
                             const Eigen::Ref<const Eigen::VectorXd>& ub);

  QpSettings settings_;
  int max_n_, max_m_;
  int n_ = 0, m_ = 0, q_ = 0;
  CompressedRowsView C_;       // rows of the current solve
  CompressedRows dense_rows_;  // storage when C is given dense (empty for ConstraintInput::kCompressed)

  DenseCholeskyFactor dense_;      // H = L L' when H is given dense
  HessianFactor* factor_ = nullptr;  // the factor of the current solve (dense_ or the caller's)
  Eigen::MatrixXd M_;     // columns m_i = L^-1 a_i of the working set (n x q)
  Eigen::MatrixXd R_;     // Gram factor, M_W'M_W = R R' (lower, q x q)
  Eigen::VectorXd x0_;    // unconstrained minimiser -H^-1 g
  Eigen::VectorXd u_;     // current point in least-distance coordinates
  Eigen::VectorXd x_;     // current primal iterate x0 + L^-T u
  Eigen::VectorXd cx_;    // C x (m)
  Eigen::VectorXd cx0_;   // C x0 (m)
  Eigen::VectorXd row_norm_;  // |c_i|_2 (m)
  Eigen::VectorXd lam_;   // multipliers of the working-set rows, >= 0 for inequalities (q)
  Eigen::VectorXd rhs_;   // b_i - a_i x0 of the working-set rows (q)
  Eigen::VectorXd mp_;    // candidate's m_p (n)
  Eigen::VectorXd w_;     // R^-1 M_W' m_p (q)
  Eigen::VectorXd r_;     // dual direction R^-T w (q)
  Eigen::VectorXd z_;     // primal direction m_p - M_W r (n)
  Eigen::VectorXd work_;  // scratch (n)
  Eigen::VectorXd work2_; // scratch (n)
  Eigen::VectorXd lambda_;  // multipliers per row when the caller does not want them (m)
  Eigen::VectorXd x_saved_, lam_saved_;  // the point before a refinement pass (n, q)
  std::vector<int> active_row_;           // row per working-set position
  std::vector<std::int8_t> active_side_;  // side per working-set position
  std::vector<std::int8_t> working_set_;  // per row: side if in the working set, else 0
  std::vector<std::int8_t> ignored_row_;  // per row: 1 for numerically zero rows
  std::vector<std::int8_t> equality_row_; // per row: 1 when lb == ub
  int cand_row_ = 0;
  std::int8_t cand_side_ = 0;
  IndexRange cand_range_;     // where m_p may be nonzero
  double cand_rhs_ = 0.0;     // b_p - a_p x0
  double cand_norm_ = 0.0;    // |m_p|
  double z_norm2_ = 0.0;      // |z|^2
};

}  // namespace cmpc
