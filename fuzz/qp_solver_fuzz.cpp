// libFuzzer target: our three QP solvers on random problems decoded from the input bytes (sizes,
// H (positive definite, semidefinite or indefinite), g, C, bounds with infinities, NaN, huge and
// tiny values, lb > ub). Every solve must return a status, never crash, trip a sanitizer or hang
// (libFuzzer's -timeout); an optimal answer must be finite.
#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"

namespace {

constexpr int kMaxN = 12, kMaxM = 24;

/// Reads the input as a stream; past its end, zeros.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// A number: mostly moderate values, sometimes a special one.
  double number() {
    const std::uint8_t kind = byte();
    const std::int16_t raw = static_cast<std::int16_t>(byte() | (byte() << 8));
    const double x = raw / 1024.0;
    switch (kind % 32) {
      case 0: return std::numeric_limits<double>::infinity();
      case 1: return -std::numeric_limits<double>::infinity();
      case 2: return std::numeric_limits<double>::quiet_NaN();
      case 3: return x * 1e12;
      case 4: return x * 1e-12;
      case 5: return 0.0;
      default: return x;
    }
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

void check(const cmpc::QpInfo& info, const Eigen::VectorXd& U, const char* solver) {
  const int s = static_cast<int>(info.status);
  if (s < 0 || s > static_cast<int>(cmpc::QpStatus::kInvalidInput)) {
    std::fprintf(stderr, "%s returned status %d\n", solver, s);
    std::abort();
  }
  if (info.status == cmpc::QpStatus::kOptimal && !U.allFinite()) {
    std::fprintf(stderr, "%s: optimal with a non-finite solution\n", solver);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const int n = 1 + in.byte() % kMaxN;
  const int m = in.byte() % (kMaxM + 1);
  const std::uint8_t h_kind = in.byte() % 3;  // 0: A'A + eps I, 1: A'A (maybe singular), 2: raw symmetric
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = in.number();
  Eigen::MatrixXd H = h_kind == 2 ? Eigen::MatrixXd(0.5 * (A + A.transpose())) : Eigen::MatrixXd(A.transpose() * A);
  if (h_kind == 0) H.diagonal().array() += 1e-3;
  Eigen::VectorXd g(n), lb(m), ub(m);
  Eigen::MatrixXd C(m, n);
  for (int i = 0; i < n; ++i) g[i] = in.number();
  for (int r = 0; r < m; ++r)
    for (int j = 0; j < n; ++j) C(r, j) = in.byte() % 3 == 0 ? 0.0 : in.number();
  for (int r = 0; r < m; ++r) {
    lb[r] = in.number();
    ub[r] = in.byte() % 4 == 0 ? lb[r] : in.number();  // equalities, and lb > ub sometimes
  }
  std::int8_t warm[kMaxM];
  for (int r = 0; r < m; ++r) warm[r] = static_cast<std::int8_t>(static_cast<int>(in.byte() % 3) - 1);
  const bool use_warm = in.byte() % 2 == 0;

  cmpc::QpSettings settings;
  settings.max_iterations = 200;
  settings.ipm_max_iterations = 60;
  static cmpc::DualActiveSetSolver active_set(kMaxN, kMaxM, settings);
  static cmpc::InteriorPointSolver interior_point(kMaxN, kMaxM, settings);
  static cmpc::LeastDistanceSolver least_distance(kMaxN, kMaxM, settings);
  Eigen::VectorXd U = Eigen::VectorXd::Zero(n), lambda = Eigen::VectorXd::Zero(m);
  const cmpc::QpInfo a = active_set.solve(H, g, C, lb, ub, U, lambda,
                                          use_warm ? cmpc::WorkingSetView(warm, m) : cmpc::WorkingSetView{});
  check(a, U, "dual active set");
  U.setZero();
  lambda.setZero();
  const cmpc::QpInfo b = interior_point.solve(H, g, C, lb, ub, U, lambda);
  check(b, U, "interior point");
  U.setZero();
  lambda.setZero();
  const cmpc::QpInfo c = least_distance.solve(H, g, C, lb, ub, U, lambda,
                                              use_warm ? cmpc::WorkingSetView(warm, m) : cmpc::WorkingSetView{});
  check(c, U, "least distance");
  return 0;
}
