#pragma once
// Each subcommand of `cmpc` lives in its own file of src/app and registers itself here, so the
// tool grows without a central list:
//   static const bool kRegistered = cmpc::app::register_command(&add_bench_command);
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <string>
#include <vector>

namespace cmpc::app {

/// Exit codes of every subcommand (docs/scenarios.md, "Running"): 0 success, 1 ran but failed, 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

/// ">= 0" for a numeric option (CLI::NonNegativeNumber's message prints the whole double range,
/// 300 digits): "--seed: expected a number >= 0, got -1".
inline const CLI::Validator kNonNegative(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(v >= 0)) return "expected a number >= 0, got " + text;
      return {};
    },
    ">= 0", "NONNEGATIVE");
/// "> 0", the same way.
inline const CLI::Validator kPositive(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(v > 0)) return "expected a number > 0, got " + text;
      return {};
    },
    "> 0", "POSITIVE");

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
