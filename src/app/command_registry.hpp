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

/// A numeric option's lower bound, with a short message (CLI::NonNegativeNumber's prints the whole
/// double range, 300 digits): "--seed: expected a number >= 0, got -1".
inline CLI::Validator number_at_least_zero(bool strictly_positive) {
  const std::string bound = strictly_positive ? "> 0" : ">= 0";
  return CLI::Validator(
      [strictly_positive, bound](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = strictly_positive ? v > 0 : v >= 0;  // false for NaN
        if (end == text.c_str() || *end != '\0' || !ok) return "expected a number " + bound + ", got " + text;
        return {};
      },
      bound, strictly_positive ? "POSITIVE" : "NONNEGATIVE");
}
inline const CLI::Validator kNonNegative = number_at_least_zero(false);
inline const CLI::Validator kPositive = number_at_least_zero(true);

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
