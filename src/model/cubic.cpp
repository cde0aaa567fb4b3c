#include "model/cubic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace spp::model {

double largestNonNegativeRoot(double p, double q) {
  double v;
  if (p > 0.0 && q * q <= p * p * p) {
    // Three real roots: the trigonometric form gives the largest one directly.
    const double sp = std::sqrt(p);
    const double c = std::clamp(-q / (p * sp), -1.0, 1.0);
    v = 2.0 * sp * std::cos(std::acos(c) / 3.0);
  } else {
    // One real root; with f(0) = 2q it is positive iff q < 0.
    if (q > 0.0) return std::numeric_limits<double>::quiet_NaN();
    if (q == 0.0) return 0.0;
    const double d = std::sqrt(q * q - p * p * p);
    v = std::cbrt(-q + d) + std::cbrt(-q - d);
  }
  // Two Newton steps take the closed forms to full precision near the fold
  // and where Cardano's sum cancels.
  for (int i = 0; i < 2; ++i) {
    const double f = v * (v * v - 3.0 * p) + 2.0 * q;
    const double df = 3.0 * (v * v - p);
    if (df <= 0.0) break;
    v -= f / df;
  }
  return std::max(v, 0.0);
}

}  // namespace spp::model
