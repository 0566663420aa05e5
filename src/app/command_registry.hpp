#pragma once
// Each subcommand of `cmpc` lives in its own file of src/app and registers itself here, so the
// tool grows without a central list:
//   static const bool kRegistered = cmpc::app::register_command(&add_bench_command);
#include <CLI/CLI.hpp>
#include <functional>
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

inline bool register_command(CommandAdder adder) {
  command_adders().push_back(adder);
  return true;
}

}  // namespace cmpc::app
