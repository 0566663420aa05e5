#include "cmpc/config/field_table.hpp"

#include <iomanip>
#include <sstream>

#include "cmpc/config/reader.hpp"

namespace cmpc::config {

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(15) << v;
  return s.str();
}

namespace {

std::string with_unit(const std::string& form, const char* unit) {
  return unit[0] == '\0' ? form : form + " (" + unit + ")";
}

}  // namespace

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + number_text(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + number_text(hi);
  return "(any value)";
}

bool has_key(const YamlMap& m, const std::string& key) { return m.has(key); }

double read_number(const YamlMap& m, const std::string& key, const Range& range, const char* unit) {
  const std::string form = with_unit("a number " + range.text(), unit);
  if (!m.has(key)) m.fail(key, "missing; expected " + form);
  const double v = yaml_number(m.child(key), m.file(), m.field(key));
  if (!range.contains(v)) m.fail(key, "expected " + form + ", got " + number_text(v));
  return v;
}

long read_integer(const YamlMap& m, const std::string& key, const Range& range) {
  const std::string form = "an integer " + range.text();
  if (!m.has(key)) m.fail(key, "missing; expected " + form);
  const double v = yaml_number(m.child(key), m.file(), m.field(key));
  if (v != std::floor(v) || std::abs(v) > 1e15 || !range.contains(v))
    m.fail(key, "expected " + form + ", got " + number_text(v));
  return static_cast<long>(v);
}

int read_int(const YamlMap& m, const std::string& key, const Range& range) {
  const long v = read_integer(m, key, range);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    m.fail(key, "expected an integer " + int_range(range).text() + ", got " + number_text(static_cast<double>(v)));
  return static_cast<int>(v);
}

bool read_flag(const YamlMap& m, const std::string& key) {
  if (!m.has(key)) m.fail(key, "missing; expected true or false");
  return m.boolean(key, false);
}

namespace {

/// A list of n numbers, each within range.
std::vector<double> read_list(const YamlMap& m, const std::string& key, std::size_t n, const Range& range,
                              const char* unit) {
  const std::vector<double> v = m.numbers(key, n);
  for (std::size_t i = 0; i < n; ++i)
    if (!range.contains(v[i]))
      throw YamlError(m.file(), m.field(key) + "[" + std::to_string(i) + "]",
                      "expected " + with_unit("a number " + range.text(), unit) + ", got " + number_text(v[i]),
                      yaml_line(m.child(key)[i]));
  return v;
}

}  // namespace

Vec3 read_three(const YamlMap& m, const std::string& key, const Range& range, const char* unit) {
  const std::vector<double> v = read_list(m, key, 3, range, unit);
  return Vec3(v[0], v[1], v[2]);
}

std::array<double, 4> read_four(const YamlMap& m, const std::string& key, const Range& range, const char* unit) {
  const std::vector<double> v = read_list(m, key, 4, range, unit);
  return {v[0], v[1], v[2], v[3]};
}

Pair read_pair(const YamlMap& m, const std::string& key, const Range& range, const char* unit) {
  const std::vector<double> v = read_list(m, key, 2, range, unit);
  if (v[0] > v[1]) m.fail(key, "expected [min, max] with min <= max");
  return {v[0], v[1]};
}

std::string read_string(const YamlMap& m, const std::string& key) { return m.string(key); }

std::string choice_text(const std::vector<const char*>& names) {
  if (names.size() == 1) return names[0];
  if (names.size() == 2) return std::string(names[0]) + " or " + names[1];
  std::string list = "one of: ";
  for (std::size_t i = 0; i < names.size(); ++i) list += (i > 0 ? ", " : "") + std::string(names[i]);
  return list;
}

std::size_t read_choice(const YamlMap& m, const std::string& key, const std::vector<const char*>& names,
                        const char* what) {
  const std::string expected = (names.size() == 1 ? "expected: " : "expected ") + choice_text(names);
  if (!m.has(key)) m.fail(key, "missing; " + expected);
  const YAML::Node n = m.child(key);
  if (!n.IsScalar()) m.fail(key, expected + ", got " + (n.IsSequence() ? "a list" : "a mapping"));
  for (std::size_t i = 0; i < names.size(); ++i)
    if (n.Scalar() == names[i]) return i;
  m.fail(key, "unknown " + std::string(what) + " '" + n.Scalar() + "'; " + expected);
}

}  // namespace cmpc::config
