#pragma once

// The scene layer's own view of TOML, for its .cpp files only: no header
// outside src/scene includes toml++, so that nothing else compiles it.
#include <toml++/toml.h>

#include <string>
#include <string_view>

#include "scene/input_error.h"
#include "scene/overrides.h"
#include "scene/scene.h"
#include "scene/table_reader.h"

namespace spp::scene {

// A toml++ source region as a location; `fallbackOrigin` where it has no path.
SourceLocation sourceLocation(const toml::source_region& region, const std::string& fallbackOrigin);

// Parses TOML text; a syntax error is an InputError at its line and column.
toml::table parseToml(std::string_view text, const std::string& path);
// Reads and parses a file; `what` names it in messages ("scene file").
toml::table readToml(const std::string& path, std::string_view what);

// Parses the override's value and puts it at its path in the document,
// creating tables on the way. The value keeps "--set KEY" as its origin so
// that a later error in it names the override.
void applyOverride(toml::table& document, const Override& override);

// Validates a parsed document (overrides applied) into a scene.
Scene sceneFromDocument(toml::table document, const std::string& path);

// One [initial] table for a run of these equations, over `defaults`.
simulation::InitialState readInitialState(TableReader reader, simulation::Equations equations,
                                          simulation::InitialState defaults);

}  // namespace spp::scene
