#pragma once
// Dense primal-dual interior-point QP solver (Mehrotra predictor-corrector), the independent
// cross-check of DualActiveSetSolver and the `--solver ipm` alternative.
//
// Implements the infeasible-start primal-dual method of Mehrotra, "On the implementation of a
// primal-dual interior point method", SIAM J. Optim. 2 (1992), as described for QPs in
// Nocedal & Wright, Numerical Optimization (2nd ed.), Sec. 16.6 (Algorithm 16.4), for
//   minimise 0.5 U'HU + g'U  subject to  lb <= C U <= ub     (see qp_types.hpp).
// Each finite bound of a row with lb < ub becomes a one-sided inequality a_k'U - b_k = s_k >= 0
// with multiplier z_k >= 0; rows with lb == ub are kept as equalities C_E U = b_E with free
// multipliers y. One Newton system per iteration, shared by predictor and corrector:
//   K = H + C_I' diag(z/s) C_I   (Cholesky, n x n),
//   S_E = C_E K^-1 C_E' + delta I   (Cholesky, |E| x |E|; delta regularises dependent rows).
// Infeasibility: a Farkas ray (A'z - C_E'y ~ 0 with b'z - b_E'y > 0) in the growing dual
// iterate gives kInfeasible; lb > ub on a row is reported before iterating.
// Per iteration O(m n^2 + n^3/3) flops. No allocation inside solve once constructed.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

class InteriorPointSolver {
 public:
  /// Preallocates every buffer for problems up to max_variables x max_constraints.
  InteriorPointSolver(int max_variables, int max_constraints, const QpSettings& settings = {});

  /// Solves the QP. Allocation free; reads the lower triangle of H only. Stops when every
  /// relative KKT residual (QpInfo) is <= settings.ipm_tolerance.
  /// \param H n x n symmetric positive definite, g n, C m x n (m may be 0), lb/ub m.
  /// \param[out] U n, lambda m (H U + g + C'lambda = 0, sign convention of qp_types.hpp).
  /// \return status, Newton iterations, rows judged active, objective and residuals.
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U,
               Eigen::Ref<Eigen::VectorXd> lambda);
  /// Same, without the multipliers output.
  QpInfo solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& lb,
               const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> U);

  /// Rows judged active at the last solution (m entries): the side whose multiplier dominates
  /// its slack; usable as a warm start for DualActiveSetSolver.
  WorkingSetView working_set() const { return {working_set_.data(), static_cast<std::size_t>(m_)}; }

  QpSettings& settings() { return settings_; }
  const QpSettings& settings() const { return settings_; }

 private:
  struct Problem {  // the views of the current solve
    const Eigen::Ref<const Eigen::MatrixXd>& H;
    const Eigen::Ref<const Eigen::VectorXd>& g;
    const Eigen::Ref<const Eigen::MatrixXd>& C;
    const Eigen::Ref<const Eigen::VectorXd>& lb;
    const Eigen::Ref<const Eigen::VectorXd>& ub;
  };

  void setup_rows(const Problem& qp);
  bool factorize_newton(const Problem& qp);
  void solve_newton(const Problem& qp);
  void solve_factored(Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b);
  void initialize(const Problem& qp);
  void compute_residuals(const Problem& qp);
  double relative_residual(const Problem& qp, QpInfo* info);
  bool farkas_certificate(const Problem& qp) const;
  double step_to_boundary() const;
  void predictor_corrector(const Problem& qp);
  void row_multipliers(Eigen::Ref<Eigen::VectorXd> lambda) const;
  void mark_working_set(const Problem& qp, const Eigen::Ref<const Eigen::VectorXd>& lambda);

  QpSettings settings_;
  int max_n_, max_m_;
  int n_ = 0, m_ = 0, p_ = 0, e_ = 0;  // variables, rows, one-sided inequalities, equalities

  std::vector<int> ineq_row_;            // row of C of inequality k (p)
  std::vector<std::int8_t> ineq_sign_;   // +1: c'U - lb >= 0, -1: ub - c'U >= 0 (p)
  std::vector<int> eq_row_;              // row of C of equality j (e)
  std::vector<std::int8_t> working_set_;  // (m)

  Eigen::MatrixXd K_;    // Newton matrix / its Cholesky factor (n x n)
  Eigen::MatrixXd Cs_;   // sqrt(weight)-scaled rows of C (m x n)
  Eigen::MatrixXd V_;    // L_K^-1 C_E' (n x e)
  Eigen::MatrixXd S_;    // Schur complement / its Cholesky factor (e x e)
  Eigen::VectorXd x_, y_, s_, z_;          // iterate: n, e, p, p
  Eigen::VectorXd dx_, dy_, ds_, dz_;      // Newton direction
  Eigen::VectorXd rd_, re_, ri_, rc_;      // residuals: dual n, equality e, inequality p, complementarity p
  Eigen::VectorXd b_;                      // inequality right-hand sides (p)
  Eigen::VectorXd cx_;                     // C x (m)
  Eigen::VectorXd row_work_;               // per-row scratch (m)
  Eigen::VectorXd row_weight_;             // sum of z/s over the inequalities of each row (m)
  Eigen::VectorXd row_norm_sq_;            // |c_i|^2 (m)
  Eigen::VectorXd rhs_n_, corr_n_, corr_e_;  // Newton right-hand side, refinement corrections (n, n, e)
  Eigen::VectorXd hx_, work_n_;            // H x, scratch (n)
  Eigen::VectorXd lambda_;                 // multipliers when the caller does not want them (m)
};

}  // namespace cmpc
