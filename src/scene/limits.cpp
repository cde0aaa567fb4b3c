#include "scene/limits.h"

#include <cstdio>
#include <sstream>

#include "model/parameter_list.h"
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
    return std::string("must be ") + (r.loOpen ? "> " : ">= ") + show(r.lo) +
           (r.loWhy ? std::string(" (") + r.loWhy + ")" : "") + ", got " + show(value);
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
  for (const model::ParameterInfo& info : model::kModelParameters) {
    if (auto problem = rangeProblem(info.of(p), info.range))
      return ParameterProblem{.key = info.key, .message = *problem};
  }
  return std::nullopt;
}

}  // namespace spp::scene
