#pragma once
// Reading a robot file (robots/<name>.yaml) into RobotModel (src/cmpc/robot/robot_model.hpp).
#include <string>
#include <vector>

#include "cmpc/config/field_table.hpp"

#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// Loads robots/<name>.yaml. Throws YamlError naming the file, the line and the field
/// ("robots/x.yaml:12: field `leg.thigh_m`: expected a number > 0, got -1") on a missing file,
/// malformed YAML, a missing or mistyped field, an unknown key or a non-physical value.
RobotModel load_robot_model(const std::string& yaml_path);

/// Every key of a robot file (dotted, e.g. "leg.links.thigh.mass_kg") with its expected form,
/// unit and doc, from the tables that read it (`cmpc config --robot`).
std::vector<config::FieldDoc> robot_field_docs();

}  // namespace cmpc
