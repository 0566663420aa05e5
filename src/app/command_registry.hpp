#pragma once
// Each subcommand of `cmpc` lives in its own file of src/app and registers itself here, so the
// tool grows without a central list:
//   static const bool kRegistered = cmpc::app::register_command(&add_bench_command);
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace cmpc::app {

/// Exit codes of every subcommand (DESIGN.md): 0 success, 1 ran but failed, 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

/// Adds a subcommand to `app`; the subcommand's callback stores its exit code in *exit_code.
using CommandAdder = void (*)(CLI::App& app, int* exit_code);

inline std::vector<CommandAdder>& command_adders() {
  static std::vector<CommandAdder> adders;
  return adders;
}

/// The subcommand `name` of `app`, created with `description` if no file has added it yet, so that
/// several files can add children to one group (e.g. `cmpc qp dump` and `cmpc qp solve`).
inline CLI::App* subcommand_group(CLI::App& app, const std::string& name, const std::string& description) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  CLI::App* group = app.add_subcommand(name, description);
  group->require_subcommand(1);
  return group;
}

inline bool register_command(CommandAdder adder) {
  command_adders().push_back(adder);
  return true;
}

}  // namespace cmpc::app
