#pragma once
// Strict reading of YAML mappings for data files (robots/*.yaml, scenarios/*.yaml): every value
// is type-checked, unknown keys are errors, and every error names the file, the line, the field
// path (`commands[2].gait`) and what was expected. Used at load time only (allocates, throws).
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "cmpc/math/types.hpp"

namespace cmpc {

/// A bad data file: what() is the full message "<file>:<line>: field `<field>`: <problem>".
class YamlError : public std::runtime_error {
 public:
  YamlError(const std::string& file, const std::string& field, const std::string& problem, int line = -1);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  /// True for yaml_error_from's last-resort translation (no reader checked the input first).
  bool unchecked() const { return unchecked_; }

 private:
  friend YamlError yaml_error_from(const YAML::Exception& e, const std::string& file);
  std::string file_, field_;
  bool unchecked_ = false;
};

/// Parses a YAML file; malformed YAML or a missing file become YamlError (field "" ).
YAML::Node load_yaml_file(const std::string& path);

/// A YAML exception that escaped a checked reader, as a YamlError naming the file and the line,
/// marked unchecked(): the strict fuzzer (fuzz/) reports it as a finding, since every reader is
/// meant to check its input and name the field before yaml-cpp has to.
YamlError yaml_error_from(const YAML::Exception& e, const std::string& file);

/// The text of a mapping key: a YamlError unless it is a plain scalar, e.g. `[1, 2]: 3`, named by
/// its path (`parent.[1, 2]`) with what was expected ("a name", plus `expected`).
std::string yaml_key(const YAML::Node& key, const std::string& file, const std::string& parent_path,
                     const std::string& expected);
/// The same check for the config/ readers, which report std::invalid_argument: the message is
/// "<where>.<key as YAML>: expected a name as the key (<expected>), got a list".
std::string yaml_key_or_invalid(const YAML::Node& key, const std::string& where, const std::string& expected);
/// A node as flow-style YAML text (`[1, 2]`, `{a: 1}`), for messages.
std::string yaml_flow(const YAML::Node& n);

/// A YAML mapping at `path` inside `file`, read with checked accessors.
class YamlMap {
 public:
  /// Throws YamlError unless node is a mapping (a null node is accepted as an empty mapping).
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  /// The dotted path of a child key, e.g. "terrain.friction".
  std::string field(const std::string& key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  /// Every key must be one of `allowed`; otherwise a YamlError lists them.
  void check_keys(std::initializer_list<const char*> allowed) const;
  void check_keys(const std::vector<std::string>& allowed) const;

  double number(const std::string& key) const;                  ///< required
  double number(const std::string& key, double fallback) const; ///< optional
  /// Required or optional number with a lower bound (strict: value > lo when strict is true).
  double number_at_least(const std::string& key, double lo, bool strict) const;
  double number_at_least(const std::string& key, double lo, bool strict, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// A list of exactly n numbers.
  std::vector<double> numbers(const std::string& key, std::size_t n) const;
  Vec3 vec3(const std::string& key) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  YamlMap map(const std::string& key) const;     ///< required child mapping
  YAML::Node child(const std::string& key) const; ///< raw child (may be undefined)

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  YAML::Node node_;
  std::string file_, path_;
};

/// Reads a scalar node as a number (no key context); throws YamlError on failure.
double yaml_number(const YAML::Node& n, const std::string& file, const std::string& field);
/// The source line of a node (1-based), or -1.
int yaml_line(const YAML::Node& n);

}  // namespace cmpc
