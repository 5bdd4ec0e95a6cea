// libFuzzer driver for the mesh loader; the checks are in fuzz_checks.hpp.

#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flock2::fuzz::checkMeshInput(data, size);
  return 0;
}
