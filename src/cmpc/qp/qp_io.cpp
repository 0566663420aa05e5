#include "cmpc/qp/qp_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace cmpc {

namespace {

// Sizes are checked before anything is allocated: a one-line header must not be able to ask for
// gigabytes. The largest MPC problem we build (4 feet, k=16) is 192 variables by 320 rows.
constexpr long kMaxDimension = 4000;          // n and m each
constexpr long kMaxDenseEntries = 8'000'000;  // n*n + m*n doubles (64 MB)
constexpr double kSymmetryTolerance = 1e-10;  // |H_ij - H_ji| / max(1, max |H|)

// Non-blank, non-comment lines of a stream, split into tokens, with their line numbers.
class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  // Next content line; false at end of file.
  bool next(std::vector<std::string>* tokens) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      std::istringstream split(line);
      tokens->clear();
      for (std::string t; split >> t;) tokens->push_back(t);
      if (!tokens->empty() && (*tokens)[0][0] != '#') return true;
    }
    ++line_number_;  // errors at end of file point past the last line
    return false;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw QpFormatError(name_ + ":" + std::to_string(line_number_) + ": " + message);
  }

 private:
  std::istream& in_;
  std::string name_;
  int line_number_ = 0;
};

std::string join(const std::vector<std::string>& tokens) {
  std::string s;
  for (const std::string& t : tokens) s += (s.empty() ? "" : " ") + t;
  return s.size() > 40 ? s.substr(0, 40) + "..." : s;
}

// Parses one token as a double; infinities only when allowed.
double parse_number(const LineReader& reader, const std::string& token, const std::string& what, bool allow_inf) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') reader.fail(what + ": '" + token + "' is not a number");
  if (std::isnan(value)) reader.fail(what + ": NaN is not allowed");
  if (std::isinf(value) && !allow_inf) reader.fail(what + ": '" + token + "' is not finite (only lb/ub may be infinite)");
  return value;
}

// "KEY VALUE" line with an integer value >= min_value.
long parse_size_line(LineReader& reader, const std::string& key, long min_value, const std::string& meaning) {
  std::vector<std::string> tokens;
  const std::string expected = "expected '" + key + " " + (key == "n" ? "N" : "M") + "' (" + meaning + ")";
  if (!reader.next(&tokens)) reader.fail("unexpected end of file, " + expected);
  if (tokens.size() != 2 || tokens[0] != key) reader.fail(expected + ", got '" + join(tokens) + "'");
  char* end = nullptr;
  const long value = std::strtol(tokens[1].c_str(), &end, 10);
  if (end == tokens[1].c_str() || *end != '\0') reader.fail(key + " must be an integer, got '" + tokens[1] + "'");
  if (value < min_value)
    reader.fail(key + " must be " + (min_value > 0 ? "positive" : "non-negative") + ", got " + tokens[1]);
  if (value > kMaxDimension) reader.fail(key + " = " + tokens[1] + " is too large (max " + std::to_string(kMaxDimension) + ")");
  return value;
}

// Block keyword line; `form` describes what should follow (for messages).
void expect_keyword(LineReader& reader, const std::string& key, const std::string& form) {
  std::vector<std::string> tokens;
  const std::string expected = "expected '" + key + "' followed by " + form;
  if (!reader.next(&tokens)) reader.fail("unexpected end of file, " + expected);
  if (tokens.size() != 1 || tokens[0] != key) reader.fail(expected + ", got '" + join(tokens) + "'");
}

// One data line of `count` numbers, stored in row.
template <class Row>
void read_numbers(LineReader& reader, const std::string& what, long count, bool allow_inf, Row&& row) {
  std::vector<std::string> tokens;
  if (!reader.next(&tokens))
    reader.fail("unexpected end of file, expected " + what + " with " + std::to_string(count) + " numbers");
  if (static_cast<long>(tokens.size()) != count)
    reader.fail(what + " has " + std::to_string(tokens.size()) + " numbers, expected " + std::to_string(count));
  for (long j = 0; j < count; ++j)
    row[j] = parse_number(reader, tokens[j], what + ", entry " + std::to_string(j + 1), allow_inf);
}

std::string lines_of(long count, long n) {
  return std::to_string(count) + (count == 1 ? " line" : " lines") + " of " + std::to_string(n) + " numbers";
}

void read_matrix(LineReader& reader, const std::string& key, Eigen::MatrixXd* M) {
  expect_keyword(reader, key, lines_of(M->rows(), M->cols()));
  for (Eigen::Index i = 0; i < M->rows(); ++i)
    read_numbers(reader, key + " row " + std::to_string(i + 1), M->cols(), false, M->row(i));
}

void read_vector(LineReader& reader, const std::string& key, bool allow_inf, Eigen::VectorXd* v) {
  expect_keyword(reader, key, lines_of(1, v->size()));
  if (v->size() > 0) read_numbers(reader, key, v->size(), allow_inf, *v);
}

void check_symmetric(const LineReader& reader, const Eigen::MatrixXd& H) {
  const double tol = kSymmetryTolerance * std::max(1.0, H.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < H.rows(); ++i)
    for (Eigen::Index j = i + 1; j < H.cols(); ++j)
      if (std::abs(H(i, j) - H(j, i)) > tol) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "H is not symmetric: H(%ld,%ld) = %.17g but H(%ld,%ld) = %.17g",
                      static_cast<long>(i + 1), static_cast<long>(j + 1), H(i, j), static_cast<long>(j + 1),
                      static_cast<long>(i + 1), H(j, i));
        reader.fail(buf);
      }
}

void check_bounds(const LineReader& reader, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
  for (Eigen::Index i = 0; i < lb.size(); ++i) {
    if (lb[i] == HUGE_VAL) reader.fail("lb entry " + std::to_string(i + 1) + " is +inf (a lower bound may only be -inf)");
    if (ub[i] == -HUGE_VAL) reader.fail("ub entry " + std::to_string(i + 1) + " is -inf (an upper bound may only be +inf)");
  }
}

void write_row(std::ostream& out, const double* data, Eigen::Index count, Eigen::Index stride) {
  char buf[40];
  for (Eigen::Index j = 0; j < count; ++j) {
    const double v = data[j * stride];
    if (std::isinf(v)) std::snprintf(buf, sizeof buf, "%s", v > 0 ? "inf" : "-inf");
    else std::snprintf(buf, sizeof buf, "%.17g", v);
    out << (j ? " " : "") << buf;
  }
  out << '\n';
}

}  // namespace

QpProblem parse_qp(std::istream& in, const std::string& name) {
  LineReader reader(in, name);
  QpProblem qp;
  const long n = parse_size_line(reader, "n", 1, "number of variables");
  const long m = parse_size_line(reader, "m", 0, "number of constraint rows");
  if (n * n + m * n > kMaxDenseEntries)
    reader.fail("n = " + std::to_string(n) + ", m = " + std::to_string(m) + " needs " + std::to_string(n * n + m * n) +
                " matrix entries (H and C), more than the " + std::to_string(kMaxDenseEntries) + " this reader accepts");
  qp.H.resize(n, n);
  qp.g.resize(n);
  qp.C.resize(m, n);
  qp.lb.resize(m);
  qp.ub.resize(m);
  read_matrix(reader, "H", &qp.H);
  check_symmetric(reader, qp.H);
  read_vector(reader, "g", false, &qp.g);
  read_matrix(reader, "C", &qp.C);
  read_vector(reader, "lb", true, &qp.lb);
  read_vector(reader, "ub", true, &qp.ub);
  check_bounds(reader, qp.lb, qp.ub);
  std::vector<std::string> tokens;
  if (!reader.next(&tokens)) return qp;
  if (tokens.size() != 1 || tokens[0] != "U")
    reader.fail("expected 'U' followed by 1 line of " + std::to_string(n) + " numbers, or the end of the file, got '" +
                join(tokens) + "'");
  Eigen::VectorXd U(n);
  read_numbers(reader, "U", n, false, U);
  if (reader.next(&tokens)) reader.fail("unexpected content after the U block: '" + join(tokens) + "'");
  qp.U = std::move(U);
  return qp;
}

QpProblem read_qp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw QpOpenError(path + ": cannot open the file for reading (missing or unreadable)");
  return parse_qp(in, path);
}

void write_qp(std::ostream& out, const QpProblem& qp, const Eigen::VectorXd* U) {
  const Eigen::Index n = qp.H.rows(), m = qp.C.rows();
  out << "# cmpc condensed QP: minimize 0.5 U'HU + g'U subject to lb <= C U <= ub\n";
  out << "n " << n << "\nm " << m << "\nH\n";
  for (Eigen::Index i = 0; i < n; ++i) write_row(out, qp.H.data() + i, n, n);  // row i (column major)
  out << "g\n";
  write_row(out, qp.g.data(), n, 1);
  out << "C\n";
  for (Eigen::Index i = 0; i < m; ++i) write_row(out, qp.C.data() + i, n, m);
  out << "lb\n";
  write_row(out, qp.lb.data(), m, 1);
  out << "ub\n";
  write_row(out, qp.ub.data(), m, 1);
  const Eigen::VectorXd* u = U ? U : (qp.U ? &*qp.U : nullptr);
  if (u) {
    out << "U\n";
    write_row(out, u->data(), u->size(), 1);
  }
}

void write_qp(const std::string& path, const QpProblem& qp, const Eigen::VectorXd* U) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open file for writing");
  write_qp(out, qp, U);
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace cmpc
