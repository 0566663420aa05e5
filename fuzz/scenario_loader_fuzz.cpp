// libFuzzer target: the scenario loader on arbitrary text. Bad input must end in a YamlError (a
// message naming the file and field), never a crash, a sanitizer report or a hang. With
// CMPC_FUZZ_STRICT=1 any other exception escaping the loader is reported as a finding too, and so
// is a YamlError that only the loader's last-resort translation of a yaml-cpp exception produced
// (YamlError::unchecked(): bad input, but a reader missed a check and names no field).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <typeinfo>

#include "cmpc/config/scenario_file.hpp"
#include "cmpc/config/yaml_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/cmpc_fuzz_scenario_" + std::to_string(getpid()) + ".yaml";
  static const bool strict = [] {
    const char* s = std::getenv("CMPC_FUZZ_STRICT");
    return s != nullptr && std::string(s) == "1";
  }();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const cmpc::scenario::Scenario s = cmpc::scenario::load_scenario(path);
    (void)s;
  } catch (const cmpc::YamlError& e) {
    // the expected outcome for bad input
    // (flagged, not found in the text: the input's own keys are quoted in messages)
    if (strict && e.unchecked()) {
      std::fprintf(stderr, "a yaml-cpp exception reached the loader's last resort: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    if (strict) {
      std::fprintf(stderr, "the loader let a %s escape: %s\n", typeid(e).name(), e.what());
      std::abort();
    }
  }
  return 0;
}
