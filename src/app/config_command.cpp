// `cmpc config`: every key of config/controller.yaml and config/gaits.yaml with its expected
// form, unit and meaning, as the field tables (src/cmpc/config/controller_file.hpp) read them;
// `--scenario` lists a scenario file's keys, `--robot` a robot file's, from their tables
// (config/scenario_file.hpp, config/robot_file.hpp). `--markdown` prints the same as a table with
// the default (or, for config/controller.yaml, the value), which tools/gen_docs.py puts into docs/.
#include <cctype>
#include <cstdio>
#include <memory>
#include <string>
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
  bool markdown = false;
};

std::vector<config::FieldDoc> listed_docs(const ConfigOptions& o) {
  if (o.scenario) return scenario::scenario_field_docs();
  if (o.robot) return robot_field_docs();
  std::vector<config::FieldDoc> docs = config::controller_field_docs();
  const std::vector<config::FieldDoc> gaits = config::gait_field_docs();
  docs.insert(docs.end(), gaits.begin(), gaits.end());
  return docs;
}

/// A markdown table cell: '|' escaped, code spans for keys and values; outside a code span a '<'
/// that would open an HTML tag ("robots/<robot>.yaml") is written as "&lt;".
std::string cell(const std::string& text, bool code = false) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool tag = c == '<' && i + 1 < text.size() && (std::isalpha(static_cast<unsigned char>(text[i + 1])) != 0 ||
                                                        text[i + 1] == '/');
    if (tag && !code) {
      out += "&lt;";
      continue;
    }
    if (c == '|') out += '\\';
    out += c;
  }
  if (out.empty()) return "";
  return code ? "`" + out + "`" : out;
}

/// What a doc line states as the default ("...; default 1" -> "1"; "default the COM" -> the
/// whole phrase); "" when it states none.
std::string stated_default(const std::string& doc) {
  const std::size_t at = doc.find("default ");
  if (at == std::string::npos) return "";
  std::string text = doc.substr(at + 8);
  text = text.substr(0, text.find_first_of(";()"));  // "default true (false: ...)" -> "true"
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

/// The default column: the controller's values (every key is required and the C++ defaults are
/// the file's values, a test checks it); a scenario's or a robot file's defaults of optional keys:
/// the value a value-initialised struct holds, unless the doc states another default (a reader
/// that fills it in, e.g. a terrain seed derived from the scenario's), which it then names.
std::string default_cell(const ConfigOptions& o, const config::FieldDoc& d) {
  const bool controller = !o.scenario && !o.robot;
  const std::string optional_suffix = " (optional)";
  const bool optional = d.optional || (d.form.size() > optional_suffix.size() &&
                                       d.form.compare(d.form.size() - optional_suffix.size(), std::string::npos,
                                                      optional_suffix) == 0);
  if (!controller && !optional) return "required";
  const std::string stated = controller ? "" : stated_default(d.doc);
  if (!stated.empty() && stated != d.default_value)
    return stated.find(' ') == std::string::npos ? cell(stated, true) : "see meaning";
  return d.default_value.empty() ? "-" : cell(d.default_value, true);
}

int print_markdown(const ConfigOptions& o) {
  const bool controller = !o.scenario && !o.robot;
  std::printf("| key | %s | unit | form | meaning |\n|---|---|---|---|---|\n", controller ? "value" : "default");
  for (const config::FieldDoc& d : listed_docs(o))
    std::printf("| %s | %s | %s | %s | %s |\n", cell(d.key, true).c_str(), default_cell(o, d).c_str(),
                d.unit.empty() ? "-" : cell(d.unit).c_str(), cell(d.form).c_str(), cell(d.doc).c_str());
  return kExitOk;
}

int run_config(const ConfigOptions& o) {
  if (o.markdown) return print_markdown(o);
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
  cmd->add_flag("--markdown", options->markdown,
                "print a markdown table with each key's default (config/controller.yaml: its value), as docs/ shows it");
  cmd->callback([exit_code, options] { *exit_code = run_config(*options); });
}

const bool kRegistered = register_command(&add_config_command);

}  // namespace

}  // namespace cmpc::app
