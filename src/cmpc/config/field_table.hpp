#pragma once
// Field tables: each parameter struct declares its file keys once, as a table of
// (key, member, unit, range, one-line doc). The same table reads a YAML section into the struct
// (type and range checked, errors through YamlError with the dotted path), documents the struct
// (document_fields) and compares two values field by field (differing_fields: the test that the
// C++ defaults equal config/controller.yaml).
//
// Adding a parameter: the member (with its default, the file's value) in the plain struct, one
// row {"key_unit", &Struct::member, "unit", range, "doc"} in the struct's table
// (src/cmpc/config/controller_file.cpp), and the key with its value in config/controller.yaml;
// the defaults test, `cmpc config` and the overrides pick it up from the row.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "cmpc/math/types.hpp"

namespace cmpc {
class YamlMap;  // cmpc/config/reader.hpp: only the readers' .cpp files include it (and yaml-cpp)
}

namespace cmpc::config {

/// Allowed values of a number (each element of a list): [lo, hi], either end open.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "in [0.1, 100]", "> 0", ">= 0", "(any value)".
  std::string text() const;
};
inline Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }
inline Range at_least(double lo) { return Range{lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Range above(double lo) { return Range{lo, std::numeric_limits<double>::infinity(), true, false}; }
inline Range half_open(double lo, double hi) { return Range{lo, hi, false, true}; }

/// A field whose value is not a plain number, flag or list (the MPC's weight map, a diagonal
/// inertia, the solver's name): its own reader and comparison. `same` == nullptr: the field has
/// no C++ default (the struct's value is a placeholder the file always sets).
template <class S>
struct CustomField {
  void (*read)(const YamlMap& section, const std::string& key, S& out);
  bool (*same)(const S& a, const S& b);
  const char* form;  ///< the expected form, for documentation
};

template <class S>
using FieldMember =
    std::variant<double S::*, int S::*, long S::*, bool S::*, Vec3 S::*, std::array<double, 4> S::*, CustomField<S>>;

template <class S>
struct Field {
  const char* key;
  FieldMember<S> member;
  const char* unit;  ///< "" for dimensionless
  Range range;       ///< numbers and list elements; integers too
  const char* doc;
};

template <class S>
using FieldTable = std::vector<Field<S>>;

/// One documented field: what document_fields lists (and `cmpc config` prints).
struct FieldDoc {
  std::string key;   ///< dotted: "leg_control.swing_natural_frequency_hz"
  std::string form;  ///< "a number in [0.1, 100]", "true or false", ...
  std::string unit;
  std::string doc;
};

// The readers of one value (every error names section.field(key) and the expected form).
double read_number(const YamlMap& m, const std::string& key, const Range& range, const char* unit);
long read_integer(const YamlMap& m, const std::string& key, const Range& range);
bool read_flag(const YamlMap& m, const std::string& key);
Vec3 read_three(const YamlMap& m, const std::string& key, const Range& range, const char* unit);
std::array<double, 4> read_four(const YamlMap& m, const std::string& key, const Range& range, const char* unit);

/// `range` within the values of an int.
inline Range int_range(Range range) {
  range.lo = std::max(range.lo, static_cast<double>(std::numeric_limits<int>::min()));
  range.hi = std::min(range.hi, static_cast<double>(std::numeric_limits<int>::max()));
  return range;
}

template <class S>
std::vector<std::string> keys_of(const FieldTable<S>& table) {
  std::vector<std::string> keys;
  for (const Field<S>& f : table) keys.emplace_back(f.key);
  return keys;
}

/// Reads every field of `table` from `m` (each one required: the file holds every value) into
/// `out`. Does not check for unknown keys (a section may hold the fields of several tables):
/// the caller calls m.check_keys.
template <class S>
void read_fields(const YamlMap& m, const FieldTable<S>& table, S& out) {
  for (const Field<S>& f : table) {
    const std::string key = f.key;
    if (const auto* d = std::get_if<double S::*>(&f.member)) out.*(*d) = read_number(m, key, f.range, f.unit);
    else if (const auto* i = std::get_if<int S::*>(&f.member)) out.*(*i) = static_cast<int>(read_integer(m, key, int_range(f.range)));
    else if (const auto* l = std::get_if<long S::*>(&f.member)) out.*(*l) = read_integer(m, key, f.range);
    else if (const auto* b = std::get_if<bool S::*>(&f.member)) out.*(*b) = read_flag(m, key);
    else if (const auto* v = std::get_if<Vec3 S::*>(&f.member)) out.*(*v) = read_three(m, key, f.range, f.unit);
    else if (const auto* a = std::get_if<std::array<double, 4> S::*>(&f.member)) out.*(*a) = read_four(m, key, f.range, f.unit);
    else std::get<CustomField<S>>(f.member).read(m, key, out);
  }
}

/// The expected form of a field, as the reader's messages state it.
template <class S>
std::string field_form(const Field<S>& f) {
  if (std::holds_alternative<double S::*>(f.member)) return "a number " + f.range.text();
  if (std::holds_alternative<int S::*>(f.member) || std::holds_alternative<long S::*>(f.member))
    return "an integer " + f.range.text();
  if (std::holds_alternative<bool S::*>(f.member)) return "true or false";
  if (std::holds_alternative<Vec3 S::*>(f.member)) return "a list of 3 numbers " + f.range.text();
  if (std::holds_alternative<std::array<double, 4> S::*>(f.member)) return "a list of 4 numbers " + f.range.text();
  return std::get<CustomField<S>>(f.member).form;
}

/// Every field of `table` under `prefix` ("mpc" -> "mpc.alpha"), in table order.
template <class S>
void document_fields(const FieldTable<S>& table, const std::string& prefix, std::vector<FieldDoc>& out) {
  for (const Field<S>& f : table)
    out.push_back({prefix.empty() ? std::string(f.key) : prefix + "." + f.key, field_form(f), f.unit, f.doc});
}

/// The keys of the fields where a and b differ (fields without a C++ default are not compared).
template <class S>
std::vector<std::string> differing_fields(const FieldTable<S>& table, const S& a, const S& b) {
  std::vector<std::string> out;
  for (const Field<S>& f : table) {
    const bool same = std::visit(
        [&](const auto& m) {
          using M = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<M, CustomField<S>>) return m.same == nullptr || m.same(a, b);
          else return a.*m == b.*m;
        },
        f.member);
    if (!same) out.emplace_back(f.key);
  }
  return out;
}

}  // namespace cmpc::config
