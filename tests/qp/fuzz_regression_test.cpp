// Inputs the fuzzer (fuzz/qp_solver_fuzz.cpp) once crashed on, replayed under the plain build
// through the fuzzer's own decoding (fuzz/qp_fuzz_input.hpp), so a regression shows up in
// `make test` and not only in `make fuzz`.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/qp_fuzz_input.hpp"
#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"

namespace cmpc {
namespace {

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_a_status(QpStatus status) {
  const int s = static_cast<int>(status);
  return s >= static_cast<int>(QpStatus::kOptimal) && s <= static_cast<int>(QpStatus::kInvalidInput);
}

// Commit dd4239a: badly scaled rows kept their orthogonal part above the dependence tolerance
// with n rows already active, so LeastDistanceSolver appended an (n+1)-th column to its n x n
// working-set storage (out of bounds; ASan caught it). With the fix a full working set treats
// any further row as dependent: the solve returns a status and never holds more than n rows.
TEST(FuzzRegression, LeastDistanceFullWorkingSetDoesNotOverflow) {
  const std::vector<std::uint8_t> bytes =
      read_bytes(std::string(CMPC_SOURCE_DIR) + "/fuzz/corpus/qp_solver/crash-full-working-set");
  ASSERT_EQ(bytes.size(), 577u);  // the committed crashing input, unchanged
  const fuzz::FuzzQp qp = fuzz::decode_qp(bytes.data(), bytes.size());
  ASSERT_GT(qp.m, qp.n);  // more rows than variables: a full working set is reachable
  QpSettings settings;  // as the fuzz target
  settings.max_iterations = 200;
  settings.ipm_max_iterations = 60;
  const WorkingSetView warm = qp.use_warm ? WorkingSetView(qp.warm.data(), qp.warm.size()) : WorkingSetView{};

  LeastDistanceSolver least_distance(fuzz::kMaxN, fuzz::kMaxM, settings);
  Eigen::VectorXd U = Eigen::VectorXd::Zero(qp.n), lambda = Eigen::VectorXd::Zero(qp.m);
  const QpInfo info = least_distance.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda, warm);
  EXPECT_TRUE(is_a_status(info.status)) << static_cast<int>(info.status);
  EXPECT_NE(info.status, QpStatus::kInvalidInput);  // the data are finite: it was really solved
  EXPECT_LE(info.active_constraints, qp.n);
  EXPECT_TRUE(U.allFinite());
  int rows_in_working_set = 0;
  for (const std::int8_t side : least_distance.working_set()) rows_in_working_set += side != kRowInactive;
  EXPECT_LE(rows_in_working_set, qp.n);
  if (info.status == QpStatus::kOptimal) {
    const QpInfo kkt = check_kkt(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda, 1e-6);
    EXPECT_EQ(kkt.status, QpStatus::kOptimal) << "optimal but its KKT certificate fails";
  }

  // the other two solvers on the same input: a status each, no crash
  DualActiveSetSolver active_set(fuzz::kMaxN, fuzz::kMaxM, settings);
  InteriorPointSolver interior_point(fuzz::kMaxN, fuzz::kMaxM, settings);
  U.setZero();
  EXPECT_TRUE(is_a_status(active_set.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda, warm).status));
  EXPECT_TRUE(U.allFinite());
  U.setZero();
  EXPECT_TRUE(is_a_status(interior_point.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U, lambda).status));
  EXPECT_TRUE(U.allFinite());
}

}  // namespace
}  // namespace cmpc
