#pragma once
// The byte decoding of fuzz/qp_solver_fuzz.cpp, shared with the unit tests so that a crashing
// input of fuzz/corpus/qp_solver/ can be replayed as a regression test under a plain build
// (tests/qp/fuzz_regression_test.cpp). Test and fuzz code only: allocates.
#include <Eigen/Dense>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace cmpc::fuzz {

inline constexpr int kMaxN = 12, kMaxM = 24;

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

/// A QP decoded from fuzz bytes: sizes up to kMaxN x kMaxM, H positive definite, semidefinite
/// or indefinite, g, C, bounds with infinities, NaN, huge and tiny values, lb > ub, and a warm
/// start (used when use_warm).
struct FuzzQp {
  int n = 0, m = 0;
  Eigen::MatrixXd H, C;
  Eigen::VectorXd g, lb, ub;
  std::vector<std::int8_t> warm;
  bool use_warm = false;
};

inline FuzzQp decode_qp(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  FuzzQp qp;
  const int n = qp.n = 1 + in.byte() % kMaxN;
  const int m = qp.m = in.byte() % (kMaxM + 1);
  const std::uint8_t h_kind = in.byte() % 3;  // 0: A'A + eps I, 1: A'A (maybe singular), 2: raw symmetric
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = in.number();
  qp.H = h_kind == 2 ? Eigen::MatrixXd(0.5 * (A + A.transpose())) : Eigen::MatrixXd(A.transpose() * A);
  if (h_kind == 0) qp.H.diagonal().array() += 1e-3;
  qp.g.resize(n);
  qp.lb.resize(m);
  qp.ub.resize(m);
  qp.C.resize(m, n);
  for (int i = 0; i < n; ++i) qp.g[i] = in.number();
  for (int r = 0; r < m; ++r)
    for (int j = 0; j < n; ++j) qp.C(r, j) = in.byte() % 3 == 0 ? 0.0 : in.number();
  for (int r = 0; r < m; ++r) {
    qp.lb[r] = in.number();
    qp.ub[r] = in.byte() % 4 == 0 ? qp.lb[r] : in.number();  // equalities, and lb > ub sometimes
  }
  qp.warm.resize(static_cast<std::size_t>(m));
  for (int r = 0; r < m; ++r) qp.warm[r] = static_cast<std::int8_t>(static_cast<int>(in.byte() % 3) - 1);
  qp.use_warm = in.byte() % 2 == 0;
  return qp;
}

}  // namespace cmpc::fuzz
