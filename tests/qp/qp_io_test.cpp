#include "cmpc/qp/qp_io.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

namespace cmpc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kValid =
    "# cmpc condensed QP: minimize 0.5 U'HU + g'U subject to lb <= C U <= ub\n"
    "n 2\n"
    "m 3\n"
    "H\n"
    "2 0.5\n"
    "0.5 1\n"
    "g\n"
    "-1 1e-3\n"
    "C\n"
    "1 0\n"
    "0 1\n"
    "1 1\n"
    "lb\n"
    "-inf 0 1\n"
    "ub\n"
    "1 inf 1\n";

QpProblem parse(const std::string& text) {
  std::istringstream in(text);
  return parse_qp(in, "qp.txt");
}

// The message of the QpFormatError thrown by parsing text ("" when none is thrown).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const QpFormatError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(QpIo, ParsesValidFile) {
  const QpProblem qp = parse(kValid);
  ASSERT_EQ(qp.n(), 2);
  ASSERT_EQ(qp.m(), 3);
  EXPECT_DOUBLE_EQ(qp.H(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(qp.g[1], 1e-3);
  EXPECT_EQ(qp.lb[0], -kInf);
  EXPECT_EQ(qp.ub[1], kInf);
  EXPECT_DOUBLE_EQ(qp.C(2, 1), 1.0);
  EXPECT_FALSE(qp.U.has_value());
  const QpProblem with_u = parse(std::string(kValid) + "\n# solution\nU\n0.25 -0.5\n");
  ASSERT_TRUE(with_u.U.has_value());
  EXPECT_DOUBLE_EQ((*with_u.U)[1], -0.5);
}

TEST(QpIo, RoundTripIsExact) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  QpProblem qp;
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(7, 7, [&] { return normal(rng); });
  qp.H = A * A.transpose() * 1e-3;
  qp.g = Eigen::VectorXd::NullaryExpr(7, [&] { return 1e5 * normal(rng); });
  qp.C = Eigen::MatrixXd::NullaryExpr(4, 7, [&] { return normal(rng) / 3.0; });
  qp.lb = Eigen::Vector4d(-kInf, 1.0 / 3.0, -2e-300, 5.0);
  qp.ub = Eigen::Vector4d(0.1, kInf, 7e300, 5.0);
  const Eigen::VectorXd U = Eigen::VectorXd::NullaryExpr(7, [&] { return normal(rng); });
  const std::string path = ::testing::TempDir() + "qp_io_roundtrip.txt";
  write_qp(path, qp, &U);
  const QpProblem back = read_qp(path);
  EXPECT_EQ(back.H, qp.H);
  EXPECT_EQ(back.g, qp.g);
  EXPECT_EQ(back.C, qp.C);
  EXPECT_EQ(back.lb, qp.lb);
  EXPECT_EQ(back.ub, qp.ub);
  ASSERT_TRUE(back.U.has_value());
  EXPECT_EQ(*back.U, U);
  std::remove(path.c_str());
}

TEST(QpIo, NoConstraintRows) {
  const QpProblem qp = parse("n 1\nm 0\nH\n2\ng\n1\nC\nlb\n\nub\n\n");
  EXPECT_EQ(qp.m(), 0);
  std::ostringstream out;
  write_qp(out, qp);
  EXPECT_EQ(parse(out.str()).n(), 1);
}

struct Malformed {
  std::string text, expected;  // expected: a substring of the message
};

TEST(QpIo, EveryMalformedInputNamesLineAndExpectation) {
  const std::string v = kValid;
  const std::vector<Malformed> cases = {
      {replace(v, "n 2", "n -2"), "qp.txt:2: n must be positive, got -2"},
      {replace(v, "n 2", "n two"), "qp.txt:2: n must be an integer, got 'two'"},
      {replace(v, "n 2", "x 2"), "qp.txt:2: expected 'n N' (number of variables), got 'x 2'"},
      {replace(v, "m 3", "m -1"), "qp.txt:3: m must be non-negative, got -1"},
      {replace(v, "m 3\n", ""), "qp.txt:3: expected 'm M'"},
      {replace(v, "2 0.5\n", "2 0.5 7\n"), "qp.txt:5: H row 1 has 3 numbers, expected 2"},
      {replace(v, "0.5 1\n", "0.5 abc\n"), "qp.txt:6: H row 2, entry 2: 'abc' is not a number"},
      {replace(v, "0.5 1\n", "0.5 nan\n"), "qp.txt:6: H row 2, entry 2: NaN is not allowed"},
      {replace(v, "0.5 1\n", "0.6 1\n"), "qp.txt:6: H is not symmetric: H(1,2) = 0.5 but H(2,1) = 0.59999"},
      {replace(v, "-1 1e-3", "-1 inf"), "qp.txt:8: g, entry 2: 'inf' is not finite"},
      {replace(v, "g\n-1 1e-3\n", ""), "qp.txt:7: expected 'g' followed by 1 line of 2 numbers, got 'C'"},
      {replace(v, "0 1\n1 1\nlb", "0 1\nlb"), "qp.txt:12: C row 3 has 1 numbers, expected 2"},
      {replace(v, "-inf 0 1", "-inf 0"), "qp.txt:14: lb has 2 numbers, expected 3"},
      {replace(v, "-inf 0 1", "inf 0 1"), "lb entry 1 is +inf"},
      {replace(v, "1 inf 1", "1 -inf 1"), "ub entry 2 is -inf"},
      {replace(v, "ub\n1 inf 1\n", ""), "qp.txt:15: unexpected end of file, expected 'ub' followed by 1 line of 3 numbers"},
      {v + "U\n1\n", "qp.txt:18: U has 1 numbers, expected 2"},
      {v + "X\n", "qp.txt:17: expected 'U' followed by 1 line of 2 numbers, or the end of the file, got 'X'"},
      {v + "U\n1 2\n3\n", "qp.txt:19: unexpected content after the U block"},
      {"", "qp.txt:1: unexpected end of file, expected 'n N'"},
      // The fuzzer's find: a header alone must not allocate gigabytes before any data is read.
      {replace(v, "n 2", "n 20330"), "qp.txt:2: n = 20330 is too large (max 4000)"},
      {replace(replace(v, "n 2", "n 3000"), "m 3", "m 3000"), "qp.txt:3: n = 3000, m = 3000 needs 18000000 matrix entries"},
  };
  for (const Malformed& c : cases) {
    const std::string message = error_of(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos) << "got: '" << message << "'\nwanted: '" << c.expected << "'";
  }
  EXPECT_THROW(read_qp("/nonexistent/dir/qp.txt"), QpFormatError);
}

}  // namespace
}  // namespace cmpc
