// libFuzzer target: our three QP solvers on random problems decoded from the input bytes (sizes,
// H (positive definite, semidefinite or indefinite), g, C, bounds with infinities, NaN, huge and
// tiny values, lb > ub). Every solve must return a status, never crash, trip a sanitizer or hang
// (libFuzzer's -timeout); an optimal answer must be finite.
#include <Eigen/Dense>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/interior_point.hpp"
#include "cmpc/qp/least_distance.hpp"
#include "qp_fuzz_input.hpp"

namespace {

using cmpc::fuzz::kMaxM;
using cmpc::fuzz::kMaxN;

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
  cmpc::fuzz::FuzzQp qp = cmpc::fuzz::decode_qp(data, size);
  const int n = qp.n, m = qp.m;
  const Eigen::MatrixXd &H = qp.H, &C = qp.C;
  const Eigen::VectorXd &g = qp.g, &lb = qp.lb, &ub = qp.ub;
  const std::int8_t* warm = qp.warm.data();
  const bool use_warm = qp.use_warm;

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
