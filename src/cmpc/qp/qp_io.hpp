#pragma once
// Text dump format of a condensed QP (docs/outputs.md, "The QP text file"): reading with precise error
// messages and writing at full precision. Not real-time code: allocates and throws.
//
//   # cmpc condensed QP: minimize 0.5 U'HU + g'U subject to lb <= C U <= ub
//   n N
//   m M
//   H        followed by N lines of N numbers (symmetric)
//   g        followed by 1 line of N numbers
//   C        followed by M lines of N numbers
//   lb       followed by 1 line of M numbers (-inf allowed)
//   ub       followed by 1 line of M numbers (inf allowed)
//   U        optional, followed by 1 line of N numbers
// Lines starting with '#' and blank lines are ignored anywhere; numbers are separated by spaces
// or tabs. With M = 0 the C, lb and ub blocks have no data lines.
#include <Eigen/Core>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>

namespace cmpc {

/// A QP as stored in a dump file (see qp_types.hpp for the problem form).
struct QpProblem {
  Eigen::MatrixXd H;  ///< n x n, symmetric
  Eigen::VectorXd g;  ///< n
  Eigen::MatrixXd C;  ///< m x n
  Eigen::VectorXd lb, ub;  ///< m each; -inf / +inf for absent bounds
  std::optional<Eigen::VectorXd> U;  ///< n, the `U` block when present
  int n() const { return static_cast<int>(H.rows()); }
  int m() const { return static_cast<int>(C.rows()); }
};

/// Malformed dump: what() is "FILE:LINE: what was found and what was expected".
class QpFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The file could not be opened at all (missing, unreadable): not a format problem.
class QpOpenError : public QpFormatError {
 public:
  using QpFormatError::QpFormatError;
};

/// Reads a dump file. Throws QpOpenError (a QpFormatError) for a file it cannot open, QpFormatError
/// for a missing or misplaced block,
/// wrong counts, non-numbers, NaN, infinite entries outside lb/ub, lb = +inf, ub = -inf,
/// non-positive n, negative m, or an asymmetric H. (lb > ub is accepted: an infeasible QP.)
QpProblem read_qp(const std::string& path);

/// Same from a stream; `name` is used in the messages in place of the file name.
QpProblem parse_qp(std::istream& in, const std::string& name);

/// Writes qp in the dump format with 17 significant digits; the U block is `U` when given,
/// else qp.U when present. Throws std::runtime_error when the file cannot be written.
void write_qp(const std::string& path, const QpProblem& qp, const Eigen::VectorXd* U = nullptr);

/// Same to a stream.
void write_qp(std::ostream& out, const QpProblem& qp, const Eigen::VectorXd* U = nullptr);

}  // namespace cmpc
