#pragma once

#include <cmath>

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

}  // namespace spp::frame
