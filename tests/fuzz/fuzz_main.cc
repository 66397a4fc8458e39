// One libFuzzer target; SEEKSIM_FUZZ_TARGET is the function of tests/fuzz/fuzz_targets.h it drives.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  seeksim::fuzz::SEEKSIM_FUZZ_TARGET(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
