#include "scene/limits.h"

#include <sstream>

#include "scene/input_error.h"

namespace spp::scene {

std::optional<std::string> imageSideProblem(std::int64_t side) {
  if (side >= kMinImageSide && side <= kMaxImageSide) return std::nullopt;
  return "must be from " + std::to_string(kMinImageSide) + " to " + std::to_string(kMaxImageSide) +
         ", got " + std::to_string(side);
}

void checkImageSideOption(std::string_view option, std::int64_t side) {
  if (const auto problem = imageSideProblem(side)) {
    throw InputError({std::string(option), 0, 0}, "", *problem);
  }
}

std::optional<ParameterProblem> parameterProblem(const model::Parameters& p) {
  if (!(p.kappa > 0.0)) {
    std::ostringstream out;
    out << "must be > 0 (the deformation relaxes), got " << p.kappa;
    return ParameterProblem{"kappa", out.str()};
  }
  return std::nullopt;
}

}  // namespace spp::scene
