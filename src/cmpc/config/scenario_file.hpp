#pragma once
// Loading and validating scenario files through the one reader (reader.hpp). Every documented
// field is type- and range-checked, unknown keys anywhere are errors, and errors name the file,
// the line, the field (`commands[2].gait`) and what was expected (cmpc::YamlError).
// The result is a scenario::Scenario (with the simulator's sim::TerrainSpec), so this reader is
// built into cmpc_sim, not the controller library: the controller-side readers (robot, controller,
// gaits) stay free of the simulation's headers.
#include <string>
#include <vector>

#include "cmpc/config/field_table.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

/// The repository root used to resolve robots/ and config/: $CMPC_ROOT if set, else the source
/// tree the binary was built from.
std::string repo_root();

/// Reads `path`, applies `--set KEY=VALUE` assignments (dotted keys with [i] indices, values
/// parsed as YAML, e.g. "duration_s=3", "commands[1].vx_mps=0.5", "terrain.friction=0.4"), then
/// validates. Throws YamlError on bad input.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& assignments = {});

/// As load_scenario, from YAML text instead of a file (the Python module's dict scenarios): `file`
/// names it in every error ("<dict>:3: field `duration_s`: ...", lines of `yaml_text`) and a
/// relative `robot: x.yaml` is resolved against its folder. Throws YamlError on bad input.
Scenario load_scenario_text(const std::string& yaml_text, const std::string& file,
                            const std::vector<std::string>& assignments = {});

/// Every key of a scenario file with its expected form, unit and doc, from the tables that read
/// it (`cmpc config --scenario`): dotted paths, "[]" for the entries of a list
/// ("commands[].vx_mps"), "[type]" for a terrain feature's type-specific keys
/// ("terrain.features[stairs].rise_m").
std::vector<config::FieldDoc> scenario_field_docs();

}  // namespace cmpc::scenario
