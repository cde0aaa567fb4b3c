#pragma once

#include <string>

namespace spp::cli {

// The default output folder of a scene, such that two scene files never
// share one: the scene's path below the last `scenes/` folder of its path
// (scenes/gravity/zigzag1.toml: out/gravity/zigzag1), else its whole path
// made absolute (/tmp/a/b.toml: out/tmp/a/b); without the extension.
std::string defaultOutputFolder(const std::string& scenePath);

}  // namespace spp::cli
