// libFuzzer target: `cmpc qp solve`'s reader (the QP text format of docs/outputs.md) on arbitrary text,
// then a solve of whatever it accepted. Malformed files must end in an exception with a message.
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cmpc/qp/dual_active_set.hpp"
#include "cmpc/qp/qp_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  cmpc::QpProblem qp;
  try {
    qp = cmpc::parse_qp(in, "fuzz.txt");
  } catch (const std::exception&) {
    return 0;
  }
  const auto n = qp.H.rows(), m = qp.C.rows();
  if (n == 0 || n > 64 || m > 128) return 0;
  cmpc::QpSettings settings;
  settings.max_iterations = 300;
  cmpc::DualActiveSetSolver solver(static_cast<int>(n), static_cast<int>(m), settings);
  Eigen::VectorXd U = Eigen::VectorXd::Zero(n);
  (void)solver.solve(qp.H, qp.g, qp.C, qp.lb, qp.ub, U);
  return 0;
}
