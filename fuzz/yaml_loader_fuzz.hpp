#pragma once
// The body of the YAML loader fuzz targets (scenario_loader_fuzz.cpp, envelope_loader_fuzz.cpp):
// the input is written to a file and loaded. Bad input must end in a YamlError (a message naming
// the file and field), never a crash, a sanitizer report or a hang. With CMPC_FUZZ_STRICT=1 any
// other exception escaping the loader is reported as a finding too, and so is a YamlError that only
// the loader's last-resort translation of a yaml-cpp exception produced (YamlError::unchecked():
// bad input, but a reader missed a check and names no field).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <typeinfo>

#include "cmpc/config/yaml_error.hpp"

namespace cmpc::fuzz {

/// Writes data to /tmp/cmpc_fuzz_<name>_<pid>.yaml and calls load(path).
template <class Load>
int fuzz_yaml_loader(const std::uint8_t* data, std::size_t size, const char* name, Load load) {
  static const std::string path = std::string("/tmp/cmpc_fuzz_") + name + "_" + std::to_string(getpid()) + ".yaml";
  static const bool strict = [] {
    const char* s = std::getenv("CMPC_FUZZ_STRICT");
    return s != nullptr && std::string(s) == "1";
  }();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    load(path);
  } catch (const YamlError& e) {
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

}  // namespace cmpc::fuzz
