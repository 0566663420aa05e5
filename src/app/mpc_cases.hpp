#pragma once
// The canonical MPC problems of bench/cases/*.yaml (docs/benchmark.md): a robot state,
// a command and a gait phase, turned into the exact MpcInput the controller would pose.
#include <memory>
#include <string>
#include <vector>

#include "cmpc/control/controller_config.hpp"
#include "cmpc/mpc/convex_mpc.hpp"

namespace cmpc::app {

struct MpcCase {
  std::string name;
  MpcParams params;  ///< config/controller.yaml's MPC with the case's gait horizon and step
  MpcInput input;
};

/// Loads bench/cases/<name>.yaml (or a path ending in .yaml). horizon_override > 0 replaces the
/// gait's horizon. Throws YamlError naming the file, line and field (src/cmpc/config/mpc_case_file.hpp),
/// or listing the valid names when `name_or_path` is neither a case name nor a .yaml path.
MpcCase load_mpc_case(const std::string& name_or_path, int horizon_override = 0);

/// Names of every case in bench/cases, sorted.
std::vector<std::string> mpc_case_names();
/// The same as text for help and errors: "bound, gallop, stand, stand16 or trot".
std::string case_names_text();

}  // namespace cmpc::app
