// The `cmpc` executable: every tool of the project as a subcommand (see README.md and docs/).
#include <cstdio>
#include <exception>

#include "app/command_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cmpc: convex model-predictive locomotion for the MIT Cheetah 3 (simulated)"};
  app.require_subcommand(1);
  int exit_code = cmpc::app::kExitOk;
  for (cmpc::app::CommandAdder add : cmpc::app::command_adders()) add(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? cmpc::app::kExitOk : cmpc::app::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cmpc: error: %s\n", e.what());
    return cmpc::app::kExitFailed;
  }
  return exit_code;
}
