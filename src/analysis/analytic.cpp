#include "analysis/analytic.h"

#include <cmath>
#include <limits>

#include "model/cubic.h"

namespace spp::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double gammaC(const model::Parameters& p) {
  return p.kappa * p.kappa / (p.a * p.b) + 0.5 * p.kappa;
}

double freeStraightSpeed(const model::Parameters& p) {
  const double v2 = p.gamma / (1.0 + model::couplingB(p));
  return v2 > 0.0 ? std::sqrt(v2) : kNaN;
}

std::optional<CircularMotion> freeCircularMotion(const model::Parameters& p) {
  if (!(p.gamma > gammaC(p)) || !(p.b / p.a > 0.0)) return std::nullopt;
  CircularMotion c;
  c.v = std::sqrt(p.gamma - 0.5 * p.kappa);
  c.s = c.v * std::sqrt(p.b / p.a);
  const double cos2psi = p.kappa * c.s / (p.b * c.v * c.v);
  c.psi = 0.5 * std::acos(cos2psi);
  c.omega0 = std::abs(0.5 * p.a * c.s * std::sin(2.0 * c.psi));
  return c;
}

double fallingSpeed(const model::Parameters& p) {
  // In the cubic's normal form v^3 - 3 p0 v - 2 q0 = 0, eqs (3-1.12)-(3-1.13).
  const double onePlusB = 1.0 + model::couplingB(p);
  return model::largestNonNegativeRoot(p.gamma / (3.0 * onePlusB), -p.g / (2.0 * onePlusB));
}

double hopfForceGravity(const model::Parameters& p) {
  const double bb = model::couplingB(p);
  const double v2 = (p.gamma - p.kappa) / (1.0 - bb);  // eq (N1.4)
  if (!(v2 > 0.0)) return kNaN;
  const double g = 2.0 * bb * (p.gamma - gammaC(p)) / (1.0 - bb) * std::sqrt(v2);
  return g > 0.0 ? g : kNaN;
}

double hopfForceElectric(const model::Parameters& p) {
  const double gc = gammaC(p);
  return p.gamma > gc ? std::abs(p.b) * (p.gamma - gc) : kNaN;
}

double elongationFlipForce(const model::Parameters& p) {
  return p.gamma > 0.0 ? std::abs(p.b) * p.gamma : kNaN;  // h > 0: only for gamma > 0
}

double pitchforkForce(const model::Parameters& p) {
  return p.gamma < 0.0 ? -std::abs(p.b) * p.gamma / model::couplingB(p) : kNaN;
}

double pitchforkSpeed(const model::Parameters& p) {
  const double bb = model::couplingB(p);
  const double v2 = (p.gamma + p.h * bb / std::abs(p.b)) / (1.0 + bb);
  return v2 > 0.0 ? std::sqrt(v2) : kNaN;
}

}  // namespace spp::analysis
