// libFuzzer target: bytes decoded into two platelets, their poses, a medium and the
// interaction options, then the distance and the pair law (pair_kernel_check.hpp). A violated
// invariant aborts with its description, so libFuzzer saves the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tools/fuzz/pair_kernel_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem =
      claydem::fuzz::checkPairKernels(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!problem.empty()) {
    std::fprintf(stderr, "fuzz_pair_kernels: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
