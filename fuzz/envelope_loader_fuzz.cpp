// libFuzzer target: the envelope loader (robots/envelopes/*.yaml, src/cmpc/config/envelope_file.hpp)
// on arbitrary text (fuzz/yaml_loader_fuzz.hpp says what counts as a finding).
#include "cmpc/config/envelope_file.hpp"
#include "yaml_loader_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cmpc::fuzz::fuzz_yaml_loader(data, size, "envelope",
                                      [](const std::string& path) { (void)cmpc::load_envelope(path); });
}
