#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/overrides.h"
#include "scene/scene.h"

namespace spp::scene {

// Reads, overrides and validates a scene file. Throws InputError naming
// file:line:column and the key for anything malformed, mistyped, unknown or out
// of range, and for a file that cannot be read.
Scene loadScene(const std::string& path, const std::vector<Override>& overrides = {});

// The same from text in memory; `path` only names it in messages.
Scene parseScene(std::string_view text, const std::string& path,
                 const std::vector<Override>& overrides = {});

}  // namespace spp::scene
