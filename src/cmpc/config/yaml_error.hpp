#pragma once
// The one error type of every file reader (src/cmpc/config/): a bad robot, controller, gaits,
// scenario or bench-case file. Catchable without yaml-cpp (this header does not include it).
#include <stdexcept>
#include <string>

namespace YAML {
class Exception;
}

namespace cmpc {

/// A bad data file: what() is the full message "<file>:<line>: field `<field>`: <problem>".
class YamlError : public std::runtime_error {
 public:
  YamlError(const std::string& file, const std::string& field, const std::string& problem, int line = -1);
  const std::string& file() const { return file_; }
  /// 1-based source line, or -1 when unknown (a missing file, a value given on the command line).
  int line() const { return line_; }
  /// The dotted field path ("" for the whole file).
  const std::string& field() const { return field_; }
  /// The message without the "<file>:<line>: field `<field>`: " prefix.
  const std::string& problem() const { return problem_; }
  /// True for yaml_error_from's last-resort translation (no reader checked the input first).
  bool unchecked() const { return unchecked_; }

 private:
  friend YamlError yaml_error_from(const YAML::Exception& e, const std::string& file);
  std::string file_, field_, problem_;
  int line_ = -1;
  bool unchecked_ = false;
};

}  // namespace cmpc
