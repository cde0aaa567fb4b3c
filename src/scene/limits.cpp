#include "scene/limits.h"

#include <cstdio>
#include <sstream>

#include "model/forces.h"
#include "scene/input_error.h"

namespace spp::scene {
namespace {

std::string show(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

std::string formatCount(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

std::optional<std::string> rangeProblem(double value, const Range& r) {
  if (r.loOpen ? !(value > r.lo) : !(value >= r.lo)) {
    return std::string("must be ") + (r.loOpen ? "> " : ">= ") + show(r.lo) + ", got " +
           show(value);
  }
  if (!(value <= r.hi)) {
    return "must be at most " + show(r.hi) + " (" + r.why + "), got " + show(value);
  }
  return std::nullopt;
}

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
    // The deformation must relax: the one constraint the model itself has.
    return ParameterProblem{"kappa", "must be > 0 (the deformation relaxes), got " + show(p.kappa)};
  }
  const std::pair<std::string_view, double> values[] = {
      {"gamma", p.gamma}, {"kappa", p.kappa}, {"a", p.a}, {"b", p.b}};
  for (const auto& [key, value] : values) {
    const Range& r = key == "kappa" ? kKappa : kCoefficient;
    if (auto problem = rangeProblem(value, r)) return ParameterProblem{key, *problem};
  }
  for (const model::ForceField* f : model::kForces) {
    if (auto problem = rangeProblem(p.*(f->strength), kCoefficient))
      return ParameterProblem{f->key, *problem};
  }
  return std::nullopt;
}

}  // namespace spp::scene
