#include "cmpc/qp/hessian_factor.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "cmpc/qp/qp_types.hpp"

namespace cmpc {

namespace {

// Panel width of the blocked Cholesky, measured on the target machine: 24 fastest for n = 120..192,
// 32 for n <= 64 (Eigen's LLT picks n/8 rounded to 16, i.e. 8 here, and was 1.3-1.5x slower).
constexpr int kCholeskyBlock = 24;
constexpr int kCholeskyBlockSmall = 32;
constexpr int kSmallCholesky = 64;

// Unblocked left-looking Cholesky of a small diagonal block in place (lower). False when a
// pivot is not positive (or not a number).
bool cholesky_unblocked(Eigen::Ref<Eigen::MatrixXd> A) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index rest = n - k - 1;
    double pivot = A(k, k) - A.row(k).head(k).squaredNorm();
    if (!(pivot > 0.0)) return false;
    pivot = std::sqrt(pivot);
    A(k, k) = pivot;
    if (rest == 0) continue;
    if (k > 0) A.col(k).tail(rest).noalias() -= A.bottomLeftCorner(rest, k) * A.row(k).head(k).transpose();
    A.col(k).tail(rest) /= pivot;
  }
  return true;
}

// Right-looking blocked Cholesky H = L L' in place on the lower triangle of A (the upper one is
// not read): factor a panel's diagonal block, solve the panel below it, update the trailing
// lower triangle with one symmetric rank-b product.
bool cholesky_blocked(Eigen::Ref<Eigen::MatrixXd> A) {
  const int n = static_cast<int>(A.rows());
  const int block = n <= kSmallCholesky ? kCholeskyBlockSmall : kCholeskyBlock;
  for (int k = 0; k < n; k += block) {
    const int b = std::min(block, n - k), rest = n - k - b;
    if (!cholesky_unblocked(A.block(k, k, b, b))) return false;
    if (rest == 0) break;
    const auto A11 = A.block(k, k, b, b);
    auto A21 = A.block(k + b, k, rest, b);
    A11.triangularView<Eigen::Lower>().adjoint().solveInPlace<Eigen::OnTheRight>(A21);
    A.block(k + b, k + b, rest, rest).selfadjointView<Eigen::Lower>().rankUpdate(A21, -1.0);
  }
  return true;
}

}  // namespace

DenseCholeskyFactor::DenseCholeskyFactor(int max_size) : L_(std::max(1, max_size), std::max(1, max_size)) {}

bool DenseCholeskyFactor::factorize(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const int n = static_cast<int>(H.rows());
  n_ = n;
  H_ = H.data();
  H_stride_ = H.outerStride();
  Eigen::Ref<Eigen::MatrixXd> L(L_.topLeftCorner(n, n));
  for (int j = 0; j < n; ++j) L.col(j).tail(n - j) = H.col(j).tail(n - j);
  return cholesky_blocked(L) && cholesky_is_positive_definite(H, L);
}

IndexRange DenseCholeskyFactor::lower_solve(Eigen::Ref<Eigen::VectorXd> v, IndexRange nonzero) {
  const int n = n_, s = nonzero.begin;
  L_.block(s, s, n - s, n - s).triangularView<Eigen::Lower>().solveInPlace(v.segment(s, n - s));
  return {s, n};
}

void DenseCholeskyFactor::upper_solve(Eigen::Ref<Eigen::VectorXd> v) {
  L_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().transpose().solveInPlace(v.head(n_));
}

void DenseCholeskyFactor::multiply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> H(H_, n_, n_, Eigen::OuterStride<>(H_stride_));
  out.head(n_).noalias() = H.selfadjointView<Eigen::Lower>() * x.head(n_);
}

}  // namespace cmpc
