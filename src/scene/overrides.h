#pragma once

#include <string>

namespace spp::scene {

// One --set KEY=VALUE: KEY a dotted path, VALUE in TOML syntax.
struct Override {
  std::string key;
  std::string value;
  // The option the user typed that stands for the key ("--from 0 --to 1e+06"
  // for time.duration), named by errors; empty: "--set KEY".
  std::string origin{};
};

// Splits "model.g=0.5"; throws InputError when there is no key or no '='.
Override parseOverride(const std::string& argument);

}  // namespace spp::scene
