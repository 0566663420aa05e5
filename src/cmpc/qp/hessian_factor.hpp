#pragma once
// What the least-distance solver (least_distance.hpp) needs of the Hessian H = L L': with
// u = L'(U - x0) its iterates live in coordinates where the objective is 0.5 |u|^2, and it only
// ever applies L^-1 (to a constraint row a_i when the row enters the working set, and to g for
// x0 = -L^-T L^-1 g), L^-T (back from u to U) and H itself (the residuals, from the data). Any
// factor with those three products serves: the dense Cholesky factor below (O(n^2) per product),
// or the stage-wise Riccati factor of the MPC (src/cmpc/mpc/stagewise_factor.hpp, O(k) per
// product, H never formed).
//
// Products are in place on caller-owned vectors; a factor holds its own scratch, sized once, so
// none of them allocates.
#include <Eigen/Core>

namespace cmpc {

/// Half-open index range [begin, end).
struct IndexRange {
  int begin = 0;
  int end = 0;
};

class HessianFactor {
 public:
  virtual ~HessianFactor() = default;
  /// n: H is n x n. Valid after a successful factorisation.
  virtual int size() const = 0;
  /// v = L^-1 v in place. On entry v is zero outside `nonzero` (a constraint row's support);
  /// returns the range outside which the result is zero (the caller's products skip the rest).
  virtual IndexRange lower_solve(Eigen::Ref<Eigen::VectorXd> v, IndexRange nonzero) = 0;
  /// v = L^-T v in place.
  virtual void upper_solve(Eigen::Ref<Eigen::VectorXd> v) = 0;
  /// out = H x, from the problem data (not from L): the solver's residuals check the factor.
  virtual void multiply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) = 0;
};

/// The dense Cholesky factor H = L L' (lower), blocked right-looking, of a caller-owned H that
/// must outlive the solve (multiply reads its lower triangle).
class DenseCholeskyFactor final : public HessianFactor {
 public:
  explicit DenseCholeskyFactor(int max_size);
  /// Factorises the lower triangle of H (n x n, n <= max_size). False when H is not
  /// numerically positive definite (cholesky_is_positive_definite) or a pivot is not a number.
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& H);

  int size() const override { return n_; }
  /// Forward substitution from the row's first nonzero: the result is zero before it.
  IndexRange lower_solve(Eigen::Ref<Eigen::VectorXd> v, IndexRange nonzero) override;
  void upper_solve(Eigen::Ref<Eigen::VectorXd> v) override;
  void multiply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) override;

 private:
  int n_ = 0;
  Eigen::MatrixXd L_;
  const double* H_ = nullptr;  // the factorised H (lower triangle read), column-major
  Eigen::Index H_stride_ = 0;
};

}  // namespace cmpc
