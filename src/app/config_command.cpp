// `cmpc config`: every key of config/controller.yaml and config/gaits.yaml with its expected
// form, unit and meaning, as the field tables (src/cmpc/config/controller_file.hpp) read them.
#include <cstdio>
#include <vector>

#include "app/command_registry.hpp"
#include "cmpc/config/controller_file.hpp"

namespace cmpc::app {

namespace {

int run_config() {
  std::vector<config::FieldDoc> docs = config::controller_field_docs();
  const std::vector<config::FieldDoc> gaits = config::gait_field_docs();
  docs.insert(docs.end(), gaits.begin(), gaits.end());
  for (const config::FieldDoc& d : docs)
    std::printf("%-48s %-10s %-44s %s\n", d.key.c_str(), d.unit.empty() ? "-" : d.unit.c_str(), d.form.c_str(),
                d.doc.c_str());
  return kExitOk;
}

void add_config_command(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "config", "List every key of config/controller.yaml and config/gaits.yaml: unit, expected form, meaning");
  cmd->callback([exit_code] { *exit_code = run_config(); });
}

const bool kRegistered = register_command(&add_config_command);

}  // namespace

}  // namespace cmpc::app
