#pragma once

#include <string>

#include "scene/scene.h"

// A scene written back out with every value resolved (defaults included), in
// the order and with the names of the scene format: as TOML, a scene file
// that `spp` reads back to the same scene; as JSON, for run.json. Numbers are
// written in the shortest form that reads back to the same double.
namespace spp::scene {

std::string resolvedSceneToml(const Scene& scene);
std::string resolvedSceneJson(const Scene& scene);

}  // namespace spp::scene
