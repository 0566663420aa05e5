// `cmpc config`: every key of config/controller.yaml and config/gaits.yaml with its expected
// form, unit and meaning, as the field tables (src/cmpc/config/controller_file.hpp) read them;
// `--scenario` lists a scenario file's keys, `--robot` a robot file's, from their tables
// (config/scenario_file.hpp, config/robot_file.hpp).
#include <cstdio>
#include <memory>
#include <vector>

#include "app/command_registry.hpp"
#include "cmpc/config/controller_file.hpp"
#include "cmpc/config/robot_file.hpp"
#include "cmpc/config/scenario_file.hpp"

namespace cmpc::app {

namespace {

struct ConfigOptions {
  bool scenario = false;
  bool robot = false;
};

std::vector<config::FieldDoc> listed_docs(const ConfigOptions& o) {
  if (o.scenario) return scenario::scenario_field_docs();
  if (o.robot) return robot_field_docs();
  std::vector<config::FieldDoc> docs = config::controller_field_docs();
  const std::vector<config::FieldDoc> gaits = config::gait_field_docs();
  docs.insert(docs.end(), gaits.begin(), gaits.end());
  return docs;
}

int run_config(const ConfigOptions& o) {
  for (const config::FieldDoc& d : listed_docs(o))
    std::printf("%-48s %-10s %-44s %s\n", d.key.c_str(), d.unit.empty() ? "-" : d.unit.c_str(), d.form.c_str(),
                d.doc.c_str());
  return kExitOk;
}

void add_config_command(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "config", "List every key of config/controller.yaml and config/gaits.yaml (or of a scenario or robot file): "
                "unit, expected form, meaning");
  auto options = std::make_shared<ConfigOptions>();
  CLI::Option* scenario =
      cmd->add_flag("--scenario", options->scenario, "list the keys of a scenario file (scenarios/*.yaml)");
  cmd->add_flag("--robot", options->robot, "list the keys of a robot file (robots/*.yaml)")->excludes(scenario);
  cmd->callback([exit_code, options] { *exit_code = run_config(*options); });
}

const bool kRegistered = register_command(&add_config_command);

}  // namespace

}  // namespace cmpc::app
