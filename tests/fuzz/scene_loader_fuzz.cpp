// libFuzzer driver for the scene loader; the checks are in fuzz_checks.hpp.

#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flock2::fuzz::checkSceneInput(data, size);
  return 0;
}
