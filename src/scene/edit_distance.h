#pragma once

#include <cstddef>
#include <string_view>

namespace spp::scene {

// Optimal string alignment distance: insertions, deletions, substitutions and
// swaps of neighbours ("widht") each count one. For "did you mean".
std::size_t editDistance(std::string_view a, std::string_view b);

}  // namespace spp::scene
