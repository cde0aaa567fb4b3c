#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace spp::scene {

// One --set KEY=VALUE: KEY a dotted path, VALUE in TOML syntax.
struct Override {
  std::string key;
  std::string value;
};

// Splits "model.g=0.5"; throws InputError when there is no key or no '='.
Override parseOverride(const std::string& argument);

// Parses the value and puts it at its path in the document, creating tables on
// the way. The value keeps "--set KEY" as its origin so that a later error in
// it names the override.
void applyOverride(toml::table& document, const Override& override);

}  // namespace spp::scene
