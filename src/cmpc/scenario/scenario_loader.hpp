#pragma once
// Loading and validating scenario files. Every documented field is type- and range-checked,
// unknown keys anywhere are errors, and errors name the file, the line, the field
// (`commands[2].gait`) and what was expected (cmpc::YamlError).
#include <string>
#include <vector>

#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

/// The repository root used to resolve robots/ and config/: $CMPC_ROOT if set, else the source
/// tree the binary was built from.
std::string repo_root();

/// Reads `path`, applies `--set KEY=VALUE` assignments (dotted keys with [i] indices, values
/// parsed as YAML, e.g. "duration_s=3", "commands[1].vx_mps=0.5", "terrain.friction=0.4"), then
/// validates. Throws YamlError on bad input.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& assignments = {});

}  // namespace cmpc::scenario
