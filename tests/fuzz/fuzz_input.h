#pragma once

// What the fuzzer does with one input, shared with the test that replays the
// inputs it found (tests/fuzz/crashes/): the first byte picks a reader (its
// value modulo 3: a scene file, a sweep file, --set lines over a valid scene),
// the rest is the text. Any input may be refused with an InputError naming
// where; nothing may crash, hang, leak, or throw anything else.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scene/input_error.h"
#include "scene/overrides.h"
#include "scene/resolved_scene.h"
#include "scene/scene_loader.h"
#include "scene/sweep.h"

namespace spp::fuzz {

// A valid scene that --set overrides are applied to.
inline constexpr std::string_view kScene = R"([model]
gamma = 3.0
kappa = 0.2
g = 1.2
[initial]
v = [0.5, 0.1]
S = [0.1, 0.0]
)";

// Where a sweep's base is looked up from: a file in the seed corpus folder,
// so that the shipped bases (../../../scenes/...) resolve.
inline const std::string kSweepPath = std::string(SPP_SOURCE_DIR) + "/tests/fuzz/corpus/sweep.toml";

inline void parseAScene(std::string_view text) {
  const spp::scene::Scene s = spp::scene::parseScene(text, "fuzz.toml");
  // What is accepted is written back and read again to the same scene.
  const std::string again = spp::scene::resolvedSceneToml(s);
  if (spp::scene::resolvedSceneToml(spp::scene::parseScene(again, "again.toml")) != again)
    throw std::logic_error("a scene written back does not read back the same");
}

inline void parseASweep(std::string_view text) { spp::scene::parseSweep(text, kSweepPath); }

inline void applyOverrides(std::string_view text) {
  std::vector<spp::scene::Override> overrides;
  std::size_t start = 0;
  while (start <= text.size() && overrides.size() < 16) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    overrides.push_back(spp::scene::parseOverride(std::string(text.substr(start, end - start))));
    start = end + 1;
  }
  spp::scene::parseScene(kScene, "base.toml", overrides);
}

inline void runInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        parseAScene(text);
        break;
      case 1:
        parseASweep(text);
        break;
      default:
        applyOverrides(text);
        break;
    }
  } catch (const spp::scene::InputError&) {
    // Refused, with a location: what bad input must do.
  }
}

}  // namespace spp::fuzz
