// libFuzzer target: the scenario loader on arbitrary text (fuzz/yaml_loader_fuzz.hpp says what
// counts as a finding).
#include "cmpc/config/scenario_file.hpp"
#include "yaml_loader_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cmpc::fuzz::fuzz_yaml_loader(data, size, "scenario",
                                      [](const std::string& path) { (void)cmpc::scenario::load_scenario(path); });
}
