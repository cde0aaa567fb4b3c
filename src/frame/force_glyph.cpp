#include "frame/force_glyph.h"

#include <cmath>

namespace spp::frame {

Vec2 forceDirection(const model::ForceField& f, double strength) {
  return Vec2(f.force[0], f.force[1]).normalized() * (strength > 0 ? 1.0 : -1.0);
}

void appendFieldLines(const model::ForceField& f, const Vec2& centre, double side,
                      const Color& color, double u, View& view) {
  // The axis of the tensor (Q11, Q12) = q (cos 2a, sin 2a) / 2 is at angle a.
  const double angle = 0.5 * std::atan2(f.tensor[1], f.tensor[0]);
  const Vec2 along(std::cos(angle), std::sin(angle)), across(-along.y(), along.x());
  const double l = 0.7 * side;
  for (double y : {-0.22 * side, 0.0, 0.22 * side}) {
    const Vec2 middle = centre + y * across;
    view.shapes.emplace_back(Arrow{.from = middle - 0.5 * l * along,
                                   .to = middle + 0.5 * l * along,
                                   .color = color,
                                   .widthPx = 2.0 * u,
                                   .headLengthPx = 10.0 * u,
                                   .headWidthPx = 8.0 * u,
                                   .doubleHeaded = true});
  }
}

}  // namespace spp::frame
