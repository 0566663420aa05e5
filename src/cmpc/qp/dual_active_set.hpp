#pragma once
// Dense dual active-set QP solver (the project's primary solver).
//
// Implements the dual method of Goldfarb & Idnani, "A numerically stable dual method for solving
// strictly convex quadratic programs", Math. Programming 27 (1983), for
//   minimise 0.5 U'HU + g'U  subject to  lb <= C U <= ub     (see qp_types.hpp)
// with two-sided rows handled natively: a violated row enters the working set at the side it
// violates (normal +c_i for lb, -c_i for ub), equality rows (lb == ub) are never dropped.
//
// Factorisation: H = L L' (Cholesky), J = L^-T Q with J'N_W = [R; 0], R upper triangular
// (|W| x |W|). Adding a row applies one Householder reflection to the trailing columns of J;
// dropping one restores R with Givens rotations. Per iteration O(n^2 + m n) flops; when C is
// sparse (<= 25% nonzeros, e.g. friction rows) it is held row-compressed (CompressedRows, whose
// capacity is a quarter of max_m x max_n), so C U and J'c_i cost O(nnz) and O(nnz_i n).
// Degeneracy: a row whose direction is numerically dependent on the working set
// (|J2'n| <= dependence_tolerance |J'n|) triggers a pure dual step that drops a blocking row;
// without a blocking row the problem is infeasible. Every full step strictly increases the dual
// objective, so the method cannot cycle; max_iterations bounds the work in floating point.
//
// Accuracy: the result's residuals are recomputed from the data; when they miss the tolerances,
// up to three passes of iterative refinement on the final working set's KKT system (with J, R)
// recover the accuracy, else the result is kNumericalFailure with its residuals.
// Warm start: the rows of a given working set are added first (rows that are dependent on
// those already added, or whose side has an infinite bound, are skipped), U is set to the
// equality-constrained minimiser and rows with wrong-sign multipliers are dropped one at a
// time; the usual iterations follow, so the result equals the cold-start solution.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "cmpc/qp/compressed_rows.hpp"
#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

class DualActiveSetSolver {
 public:
  /// Preallocates every buffer for problems up to max_variables x max_constraints.
  DualActiveSetSolver(int max_variables, int max_constraints, const QpSettings& settings = {});

  /// Solves the QP. Allocation free; reads the lower triangle of H only.
  /// \param H n x n symmetric positive definite, g n, C m x n (m may be 0), lb/ub m.
  /// \param[out] U n: the minimiser (the last iterate when not optimal; always finite).
  /// \param[out] lambda m: multipliers, H U + g + C'lambda = 0 (sign convention of qp_types.hpp).
  /// \param warm_start empty, or m entries kRowAtLower/kRowInactive/kRowAtUpper.
  /// \return status, iterations (adds + drops after the warm-start rows), |W|, objective and
  ///   KKT residuals. Sizes above capacity or inconsistent, or non-finite data: kInvalidInput.
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
               Eigen::Ref<Eigen::VectorXd> lambda, WorkingSetView warm_start = {});
  /// Same, without the multipliers output.
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
               WorkingSetView warm_start = {});

  /// Working set of the last solve (m entries), e.g. to warm start the next one.
  WorkingSetView working_set() const { return {working_set_.data(), static_cast<std::size_t>(m_)}; }

  QpSettings& settings() { return settings_; }
  const QpSettings& settings() const { return settings_; }
  int max_variables() const { return max_n_; }
  int max_constraints() const { return max_m_; }

 private:
  // One step of the method: what to do with the candidate row after computing directions.
  enum class StepKind { kFull, kPartial, kDualOnly, kInfeasible };

  QpStatus prepare(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                   const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                   const Eigen::Ref<const Eigen::VectorXd>& ub);
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& H);
  void apply_warm_start(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                        const Eigen::Ref<const Eigen::VectorXd>& ub, const Eigen::Ref<const Eigen::VectorXd>& g,
                        WorkingSetView warm_start, int* iterations);
  QpStatus iterate(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                   const Eigen::Ref<const Eigen::VectorXd>& ub, int* iterations);
  StepKind add_row(int row, std::int8_t side, double bound, double* violation, int* iterations);
  int most_violated_row(const Eigen::Ref<const Eigen::VectorXd>& lb, const Eigen::Ref<const Eigen::VectorXd>& ub,
                        std::int8_t* side) const;
  void load_normal(const Eigen::Ref<const Eigen::MatrixXd>& C, int row, std::int8_t side);
  void build_sparse_rows(const Eigen::Ref<const Eigen::MatrixXd>& C);
  void multiply_C(const Eigen::Ref<const Eigen::MatrixXd>& C);  // cx_ = C x_
  void compute_directions();
  bool normal_is_dependent() const;
  void append_to_working_set(int row, std::int8_t side, double multiplier);
  void drop_from_working_set(int position);
  void solve_equality_subproblem(const Eigen::Ref<const Eigen::VectorXd>& lb,
                                 const Eigen::Ref<const Eigen::VectorXd>& ub,
                                 const Eigen::Ref<const Eigen::VectorXd>& g);
  int most_negative_multiplier() const;
  void finish(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
              const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
              const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
              Eigen::Ref<Eigen::VectorXd> lambda, QpInfo* info);
  // lambda, objective and residuals of x_ from the data (leaves H x, C'lambda, C x in work_n_, d_, cx_)
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
                const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> lambda, QpInfo* info);
  void refine_on_working_set(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::VectorXd>& lb,
                             const Eigen::Ref<const Eigen::VectorXd>& ub);

  QpSettings settings_;
  int max_n_, max_m_;
  int n_ = 0, m_ = 0, q_ = 0;  // problem sizes of the current solve, working-set size
  int factored_n_ = -1;        // size of the factor held in L_/J0_ (for reuse_factorization)

  Eigen::MatrixXd L_;    // Cholesky factor of H (lower), capacity max_n x max_n
  Eigen::MatrixXd J0_;   // L^-T (upper), kept for reuse_factorization
  Eigen::MatrixXd J_;    // L^-T Q, updated as rows enter and leave
  Eigen::MatrixXd R_;    // upper triangular, J'N_W = [R; 0]
  Eigen::VectorXd x_;    // current primal iterate (n)
  Eigen::VectorXd cx_;   // C x (m)
  Eigen::VectorXd row_norm_;  // ||c_i||_2 (m)
  Eigen::VectorXd normal_;    // normal of the candidate row, -side * c_p (n)
  Eigen::VectorXd d_;    // J' normal (n)
  Eigen::VectorXd z_;    // primal direction J2 J2' normal (n)
  Eigen::VectorXd r_;    // dual direction R^-1 J1' normal (|W|)
  Eigen::VectorXd u_;    // multipliers of the working-set rows, >= 0 for inequalities (|W|)
  Eigen::VectorXd work_n_;     // scratch (n)
  Eigen::VectorXd work_n2_;    // scratch (n)
  Eigen::VectorXd lambda_;     // multipliers per row when the caller does not want them (m)
  Eigen::VectorXd x_saved_, u_saved_;  // the point before a refinement pass (n, |W|)
  std::vector<int> active_row_;            // row index per working-set position
  std::vector<std::int8_t> active_side_;   // side per working-set position
  std::vector<std::int8_t> working_set_;   // per row: side if in the working set, else 0
  std::vector<std::int8_t> ignored_row_;   // per row: 1 for numerically zero rows (feasible)
  std::vector<std::int8_t> equality_row_;  // per row: 1 when lb == ub
  int candidate_row_ = 0;                  // row of normal_
  std::int8_t candidate_side_ = 0;         // side of normal_
  bool sparse_rows_ = false;               // C held row-compressed below (few nonzeros)
  CompressedRows sparse_C_;                // C's nonzeros (capacity: kSparseFraction of max_m x max_n)
};

}  // namespace cmpc
