#pragma once

#include <string>
#include <vector>

#include "scene/overrides.h"
#include "scene/scene.h"

namespace spp::python {

// A validated scene and how it was made: a file (or no file: the scene of
// spp.Scene(...), built from overrides alone) and the overrides on it, so
// that replace() makes the next one as `--set` would, from the same source.
struct SceneHandle {
  std::string path;  // the file; kNoFile for a scene made in Python
  std::vector<scene::Override> overrides;
  scene::Scene scene;

  bool fromFile() const { return path != kNoFile; }
  static constexpr const char* kNoFile = "<spp.Scene>";
};

// Reads and validates, as scene::loadScene (or parseScene of no text where
// `path` is kNoFile). Throws InputError.
SceneHandle makeScene(const std::string& path, std::vector<scene::Override> overrides);

// The same source with more overrides after the ones it has.
SceneHandle withOverrides(const SceneHandle& base, const std::vector<scene::Override>& more);

}  // namespace spp::python
