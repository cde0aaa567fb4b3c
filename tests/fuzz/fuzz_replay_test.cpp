// Every input the fuzzer found (tests/fuzz/crashes/) replayed in the normal
// build: each was a crash, a hang or a leak once, and is fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/fuzz_input.h"

namespace {

TEST(FuzzFindings, EveryOneIsRefusedOrAcceptedCleanly) {
  const std::filesystem::path dir = std::filesystem::path(SPP_SOURCE_DIR) / "tests/fuzz/crashes";
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes(std::istreambuf_iterator<char>(in), {});
    EXPECT_NO_THROW(spp::fuzz::runInput(bytes.data(), bytes.size())) << entry.path();
    ++replayed;
  }
  std::printf("replayed %d fuzzer finding(s)\n", replayed);
}

}  // namespace
