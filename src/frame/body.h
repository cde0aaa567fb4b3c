#pragma once

#include <cmath>

#include "frame/frame.h"
#include "frame/palette.h"
#include "frame/shapes.h"

namespace spp::frame {

// The drawn shape of the particle for a deformation s along the angle theta:
// an ellipse of constant area pi R^2 (S is traceless: the model conserves the
// area) whose aspect ratio exp(k s) grows monotonically with s; k is the
// scene's render.deformation_scale (0: always a circle).
struct BodyShape {
  double semiMajor;
  double semiMinor;
  double angle;
};

inline BodyShape bodyShape(double s, double theta, double radius, double deformationScale) {
  const double stretch = std::exp(0.5 * deformationScale * std::abs(s));
  return {radius * stretch, radius / stretch, theta};
}

// How the animation and the trace draw the body at `at`: the ellipse, and
// its long axis n as a line a little beyond it on both sides (kAxisReach
// semi-major axes from the centre). Line widths `lineWidthPx`.
inline constexpr double kAxisReach = 1.3;
inline void appendBody(const Vec2& at, const BodyShape& body, double lineWidthPx, View& view) {
  view.shapes.emplace_back(Ellipse{.center = at,
                                   .semiMajor = body.semiMajor,
                                   .semiMinor = body.semiMinor,
                                   .angle = body.angle,
                                   .fill = palette::kBodyFill,
                                   .stroke = palette::kBodyEdge,
                                   .strokePx = lineWidthPx});
  const Vec2 n(std::cos(body.angle), std::sin(body.angle));
  const double reach = kAxisReach * body.semiMajor;
  view.shapes.emplace_back(
      solidLine({at - reach * n, at + reach * n}, palette::kAxis, lineWidthPx));
}

}  // namespace spp::frame
