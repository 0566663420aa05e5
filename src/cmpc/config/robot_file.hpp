#pragma once
// Reading a robot file (robots/<name>.yaml) into RobotModel (src/cmpc/robot/robot_model.hpp).
#include <string>

#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// Loads robots/<name>.yaml. Throws YamlError naming the file, the line and the field
/// ("robots/x.yaml:12: field `leg.thigh_m`: expected a number > 0, got -1") on a missing file,
/// malformed YAML, a missing or mistyped field, an unknown key or a non-physical value.
RobotModel load_robot_model(const std::string& yaml_path);

}  // namespace cmpc
