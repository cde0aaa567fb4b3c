// libFuzzer's entry point over scene, sweep and --set input: fuzz_input.h.
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  spp::fuzz::runInput(data, size);
  return 0;
}
