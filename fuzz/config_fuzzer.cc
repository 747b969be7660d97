// libFuzzer target for the configuration loader. ParseWalkConfig must either return a valid
// configuration or throw lipwalk::InputError with one line that starts with the source name; any
// other exception, a crash or a sanitizer report is a bug. A configuration it accepts must also
// survive ToYaml -> ParseWalkConfig unchanged, so that the effective configuration written next
// to a run's outputs always loads back.
//
// Not part of the CMake build; from the repository root:
//   clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -I src \
//     fuzz/config_fuzzer.cc src/config/*.cc -lyaml-cpp -o build-config/config_fuzzer
//   mkdir -p build-config/fuzz-corpus
//   build-config/config_fuzzer -max_total_time=60 -dict=fuzz/config.dict \
//     build-config/fuzz-corpus configs

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/error.h"
#include "config/walk_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  lipwalk::config::WalkConfig config;
  try {
    config = lipwalk::config::ParseWalkConfig(text, source);
  } catch (const lipwalk::InputError& error) {
    const std::string message = error.what();
    if (message.compare(0, source.size(), source) != 0) std::abort();
    if (message.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  // Outside the try: an accepted configuration that fails to load back is a bug.
  const lipwalk::config::WalkConfig again =
      lipwalk::config::ParseWalkConfig(lipwalk::config::ToYaml(config), "round-trip.yaml");
  if (again != config) std::abort();
  return 0;
}
