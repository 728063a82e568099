// libFuzzer target: any bytes as a `claydem run` scenario file and as a `claydem pair` file.
// The properties are in yaml_input_check.hpp; a violation aborts with its description, so
// libFuzzer saves the input (then copy it to tests/support/fuzz/yaml/, docs/hardening.md).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tools/fuzz/yaml_input_check.hpp"

namespace {

// One private folder per fuzzing process (libFuzzer -jobs/-workers run several at once).
const std::filesystem::path& folder() {
  static const std::filesystem::path path = [] {
    std::filesystem::path p = std::filesystem::temp_directory_path() /
                              ("claydem_fuzz_yaml_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem = claydem::fuzz::checkYamlInput(
      std::string_view(reinterpret_cast<const char*>(data), size), folder());
  if (!problem.empty()) {
    std::fprintf(stderr, "fuzz_scenario_yaml: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
