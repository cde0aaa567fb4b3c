#include "model/polar_view.h"

#include <cmath>

#include "model/angles.h"

namespace spp::model {

PolarState PolarView::operator()(double v1, double v2, double s11, double s12) {
  PolarState out;
  out.v = std::hypot(v1, v2);
  // S11 = (s/2) cos 2 theta, S12 = (s/2) sin 2 theta.
  out.s = 2.0 * std::hypot(s11, s12);
  if (out.v > 0.0) phi_ = wrap(std::atan2(v2, v1), kTwoPi);
  if (out.s > 0.0) theta_ = wrap(0.5 * std::atan2(s12, s11), kPi);
  out.phi = phi_;
  out.theta = theta_;
  out.psi = wrap(theta_ - phi_, kPi);
  return out;
}

TensorComponents toTensor(double v, double phi, double s, double theta) {
  return {v * std::cos(phi), v * std::sin(phi), 0.5 * s * std::cos(2.0 * theta),
          0.5 * s * std::sin(2.0 * theta)};
}

}  // namespace spp::model
