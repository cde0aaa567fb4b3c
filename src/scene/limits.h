#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "model/parameters.h"

// The ranges input values must lie in, each with its reason, shared by scene
// files, sweep files and command-line options so that they cannot disagree.
namespace spp::scene {

// An image side: at least a few pixels, at most the largest renderbuffer
// Mesa's llvmpipe offers here (GL_MAX_RENDERBUFFER_SIZE).
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 16384;

// "must be from 16 to 16384, got 5", or nothing when the side is in range.
std::optional<std::string> imageSideProblem(std::int64_t side);

// Checks one --width/--height style option; throws InputError naming it.
void checkImageSideOption(std::string_view option, std::int64_t side);

// The first parameter out of its range, as ("kappa", why), or nothing. Each
// parameter's range is its own, so a sweep can check its axes one by one.
struct ParameterProblem {
  std::string_view key;  // under [model]
  std::string message;
};
std::optional<ParameterProblem> parameterProblem(const model::Parameters& p);

}  // namespace spp::scene
