#include "scene/figure_length.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include "scene/limits.h"

namespace spp::scene {
namespace {

struct Unit {
  std::string_view name;
  double points;  // in one of it
};
constexpr Unit kUnits[] = {{"cm", 72 / 2.54}, {"mm", 72 / 25.4}, {"in", 72}, {"pt", 1}};

std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

std::optional<FigureLength> parseFigureLength(std::string_view text, std::string& why) {
  const std::string given(text);
  why = "expected a length with its unit (8.6cm, 86mm, 3.4in, 244pt) or pixels (1400), got \"" +
        given + "\"";
  std::string_view number = text;
  const Unit* unit = nullptr;
  for (const Unit& u : kUnits) {
    if (text.size() > u.name.size() && text.substr(text.size() - u.name.size()) == u.name) {
      unit = &u;
      number = text.substr(0, text.size() - u.name.size());
      break;
    }
  }
  double value = 0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (number.empty() || error != std::errc() || end != number.data() + number.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  if (!unit) {
    if (value != std::floor(value) || value < kMinImageSide || value > kMaxImageSide) {
      why = "pixels must be a whole number from " + std::to_string(kMinImageSide) + " to " +
            std::to_string(kMaxImageSide) + ", got " + given;
      return std::nullopt;
    }
    FigureLength l = FigureLength::pixels(static_cast<int>(value));
    return l;
  }
  const double pt = value * unit->points;
  if (!(pt >= kMinLengthPt - 1e-9 && pt <= kMaxLengthPt + 1e-9)) {
    why = "a figure's side must be from 1cm to 100cm, got \"" + given + "\" (" +
          shown(pt / 72 * 2.54) + "cm)";
    return std::nullopt;
  }
  return FigureLength::points(pt, given);
}

}  // namespace spp::scene
