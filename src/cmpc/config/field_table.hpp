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
#include <cstdint>
#include <limits>
#include <optional>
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
/// (lo, hi]: "> lo and <= hi", e.g. a mass that must be positive and below a plausible ceiling.
inline Range left_open(double lo, double hi) { return Range{lo, hi, true, false}; }

/// A field whose value is not a plain number, flag or list (the MPC's weight map, a diagonal
/// inertia, the solver's name): its own reader and comparison. `same` == nullptr: the field has
/// no C++ default (the struct's value is a placeholder the file always sets).
template <class S>
struct CustomField {
  void (*read)(const YamlMap& section, const std::string& key, S& out);
  bool (*same)(const S& a, const S& b);
  const char* form;  ///< the expected form, for documentation
};

/// A field whose value is one of a few names (an enum by name): `set` stores the index of the
/// name read. Errors: "unknown <what> 'x'; expected a or b" ("expected one of: a, b, c" for more
/// than two, "expected: a" for one). Not compared by differing_fields.
template <class S>
struct Choice {
  std::vector<const char*> names;
  void (*set)(S& out, std::size_t index);
  const char* what;  ///< "gait", "terrain type": names the value in messages
};

/// A [min, max] pair (min <= max; each element within the field's range).
using Pair = std::array<double, 2>;

template <class S>
using FieldMember =
    std::variant<double S::*, int S::*, long S::*, std::uint64_t S::*, bool S::*, Vec3 S::*, std::array<double, 4> S::*,
                 Pair S::*, std::string S::*, std::optional<double> S::*, std::optional<int> S::*,
                 std::optional<bool> S::*, std::optional<Pair> S::*, CustomField<S>, Choice<S>>;

/// Whether a file must hold the key. An absent optional key leaves the member as it was (its
/// default, or std::nullopt); std::optional members are always optional.
enum class Presence { kRequired, kOptional };
inline constexpr Presence kOptional = Presence::kOptional;

template <class S>
struct Field {
  const char* key;
  FieldMember<S> member;
  const char* unit;  ///< "" for dimensionless
  Range range;       ///< numbers and list elements; integers too
  const char* doc;
  Presence presence = Presence::kRequired;
};

template <class S>
using FieldTable = std::vector<Field<S>>;

/// One documented field: what document_fields lists (and `cmpc config` prints).
struct FieldDoc {
  std::string key;   ///< dotted: "leg_control.swing_natural_frequency_hz"
  std::string form;  ///< "a number in [0.1, 100]", "true or false", ...
  std::string unit;
  std::string doc;
  /// The value of a value-initialised struct, in the file's syntax ("0.45", "[0, 0, 0]", "true");
  /// "" where the member cannot say (a choice, a custom field, an unset optional). For a required
  /// field of a file whose values the struct's defaults mirror (config/controller.yaml) it is the
  /// file's value; for an optional field, what an absent key leaves.
  std::string default_value = {};
  bool optional = false;  ///< the file may leave the key out
};

/// A number in the files' syntax: up to 15 significant digits ("0.45", "1e-06", "inf").
std::string number_text(double v);

/// Whether m holds key (with a non-null value).
bool has_key(const YamlMap& m, const std::string& key);

// The readers of one value (every error names section.field(key) and the expected form; a
// missing key is an error).
double read_number(const YamlMap& m, const std::string& key, const Range& range, const char* unit);
long read_integer(const YamlMap& m, const std::string& key, const Range& range);
/// An integer within range and within the values of an int (messages state `range` as given).
int read_int(const YamlMap& m, const std::string& key, const Range& range);
bool read_flag(const YamlMap& m, const std::string& key);
Vec3 read_three(const YamlMap& m, const std::string& key, const Range& range, const char* unit);
std::array<double, 4> read_four(const YamlMap& m, const std::string& key, const Range& range, const char* unit);
/// A [min, max] pair: "expected [min, max] with min <= max" unless v[0] <= v[1].
Pair read_pair(const YamlMap& m, const std::string& key, const Range& range, const char* unit);
std::string read_string(const YamlMap& m, const std::string& key);
/// The index in `names` of the key's name.
std::size_t read_choice(const YamlMap& m, const std::string& key, const std::vector<const char*>& names,
                        const char* what);
/// "a", "a or b", "one of: a, b, c".
std::string choice_text(const std::vector<const char*>& names);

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

namespace detail {

template <class T>
struct Tag {};
inline double read_value(Tag<double>, const YamlMap& m, const std::string& k, const Range& r, const char* u) {
  return read_number(m, k, r, u);
}
inline int read_value(Tag<int>, const YamlMap& m, const std::string& k, const Range& r, const char*) {
  return read_int(m, k, r);
}
inline long read_value(Tag<long>, const YamlMap& m, const std::string& k, const Range& r, const char*) {
  return read_integer(m, k, r);
}
inline std::uint64_t read_value(Tag<std::uint64_t>, const YamlMap& m, const std::string& k, const Range& r,
                                const char*) {
  return static_cast<std::uint64_t>(read_integer(m, k, r));
}
inline bool read_value(Tag<bool>, const YamlMap& m, const std::string& k, const Range&, const char*) {
  return read_flag(m, k);
}
inline Vec3 read_value(Tag<Vec3>, const YamlMap& m, const std::string& k, const Range& r, const char* u) {
  return read_three(m, k, r, u);
}
inline std::array<double, 4> read_value(Tag<std::array<double, 4>>, const YamlMap& m, const std::string& k,
                                        const Range& r, const char* u) {
  return read_four(m, k, r, u);
}
inline Pair read_value(Tag<Pair>, const YamlMap& m, const std::string& k, const Range& r, const char* u) {
  return read_pair(m, k, r, u);
}
inline std::string read_value(Tag<std::string>, const YamlMap& m, const std::string& k, const Range&, const char*) {
  return read_string(m, k);
}
template <class T>
T read_value(Tag<std::optional<T>>, const YamlMap& m, const std::string& k, const Range& r, const char* u) {
  return read_value(Tag<T>{}, m, k, r, u);
}

inline std::string form_of(Tag<double>, const Range& r) { return "a number " + r.text(); }
inline std::string form_of(Tag<int>, const Range& r) { return "an integer " + r.text(); }
inline std::string form_of(Tag<long>, const Range& r) { return "an integer " + r.text(); }
inline std::string form_of(Tag<std::uint64_t>, const Range& r) { return "an integer " + r.text(); }
inline std::string form_of(Tag<bool>, const Range&) { return "true or false"; }
inline std::string form_of(Tag<Vec3>, const Range& r) { return "a list of 3 numbers " + r.text(); }
inline std::string form_of(Tag<std::array<double, 4>>, const Range& r) { return "a list of 4 numbers " + r.text(); }
inline std::string form_of(Tag<Pair>, const Range& r) {
  const bool any = !std::isfinite(r.lo) && !std::isfinite(r.hi);
  return any ? "[min, max], min <= max" : "[min, max], min <= max, each " + r.text();
}
inline std::string form_of(Tag<std::string>, const Range&) { return "a string"; }
template <class T>
std::string form_of(Tag<std::optional<T>>, const Range& r) {
  return form_of(Tag<T>{}, r);
}

inline std::string value_text(double v) { return number_text(v); }
inline std::string value_text(int v) { return std::to_string(v); }
inline std::string value_text(long v) { return std::to_string(v); }
inline std::string value_text(std::uint64_t v) { return std::to_string(v); }
inline std::string value_text(bool v) { return v ? "true" : "false"; }
inline std::string value_text(const std::string& v) { return v; }
template <class List>
std::string list_text(const List& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < static_cast<std::size_t>(v.size()); ++i) s += (i ? ", " : "") + number_text(v[i]);
  return s + "]";
}
inline std::string value_text(const Vec3& v) { return list_text(v); }
inline std::string value_text(const std::array<double, 4>& v) { return list_text(v); }
inline std::string value_text(const std::array<double, 2>& v) { return list_text(v); }
template <class T>
std::string value_text(const std::optional<T>& v) {
  return v ? value_text(*v) : std::string();
}

template <class M>
struct MemberType;
template <class S, class T>
struct MemberType<T S::*> {
  using type = T;
};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

}  // namespace detail

/// Whether the file may leave the field out.
template <class S>
bool is_optional(const Field<S>& f) {
  return f.presence == Presence::kOptional || std::visit(
                                                  [](const auto& m) {
                                                    using M = std::decay_t<decltype(m)>;
                                                    if constexpr (std::is_member_object_pointer_v<M>)
                                                      return detail::IsOptional<typename detail::MemberType<M>::type>::value;
                                                    else return false;
                                                  },
                                                  f.member);
}

/// Reads every field of `table` from `m` into `out`: a required field must be there, an optional
/// one absent leaves its member as it was. Does not check for unknown keys (a section may hold
/// the fields of several tables): the caller calls m.check_keys.
template <class S>
void read_fields(const YamlMap& m, const FieldTable<S>& table, S& out) {
  for (const Field<S>& f : table) {
    const std::string key = f.key;
    if (is_optional(f) && !has_key(m, key)) continue;
    std::visit(
        [&](const auto& member) {
          using M = std::decay_t<decltype(member)>;
          if constexpr (std::is_same_v<M, CustomField<S>>) member.read(m, key, out);
          else if constexpr (std::is_same_v<M, Choice<S>>) member.set(out, read_choice(m, key, member.names, member.what));
          else out.*member = detail::read_value(detail::Tag<typename detail::MemberType<M>::type>{}, m, key, f.range, f.unit);
        },
        f.member);
  }
}

/// The expected form of a field, as the reader's messages state it ("(optional)" appended for
/// a field the file may leave out).
template <class S>
std::string field_form(const Field<S>& f) {
  const std::string form = std::visit(
      [&](const auto& m) -> std::string {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, CustomField<S>>) return m.form;
        else if constexpr (std::is_same_v<M, Choice<S>>) return choice_text(m.names);
        else return detail::form_of(detail::Tag<typename detail::MemberType<M>::type>{}, f.range);
      },
      f.member);
  return is_optional(f) ? form + " (optional)" : form;
}

/// The value of field f in s, in the file's syntax ("" for choices and custom fields).
template <class S>
std::string field_value_text(const Field<S>& f, const S& s) {
  return std::visit(
      [&](const auto& m) -> std::string {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, CustomField<S>> || std::is_same_v<M, Choice<S>>) return {};
        else return detail::value_text(s.*m);
      },
      f.member);
}

/// Every field of `table` under `prefix` ("mpc" -> "mpc.alpha"), in table order, with the value
/// of a value-initialised S as its default.
template <class S>
void document_fields(const FieldTable<S>& table, const std::string& prefix, std::vector<FieldDoc>& out) {
  const S defaults{};
  for (const Field<S>& f : table)
    out.push_back({prefix.empty() ? std::string(f.key) : prefix + "." + f.key, field_form(f), f.unit, f.doc,
                   field_value_text(f, defaults), is_optional(f)});
}

/// The keys of the fields where a and b differ (fields without a C++ default and choices are not
/// compared).
template <class S>
std::vector<std::string> differing_fields(const FieldTable<S>& table, const S& a, const S& b) {
  std::vector<std::string> out;
  for (const Field<S>& f : table) {
    const bool same = std::visit(
        [&](const auto& m) {
          using M = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<M, CustomField<S>>) return m.same == nullptr || m.same(a, b);
          else if constexpr (std::is_same_v<M, Choice<S>>) return true;
          else return a.*m == b.*m;
        },
        f.member);
    if (!same) out.emplace_back(f.key);
  }
  return out;
}

}  // namespace cmpc::config
