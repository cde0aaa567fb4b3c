#include "model/full_model.h"

#include <cmath>

namespace spp::model {

FullModel::Core FullModel::coreDerivative(const Core& c) const {
  State y;
  y << 0.0, 0.0, c[0], c[1], c[2], c[3];
  State d;
  derivative(y, d);
  return d.tail<4>();
}

FullModel::Jacobian FullModel::jacobian(const Core& c) const {
  const double v1 = c[0], v2 = c[1], s11 = c[2], s12 = c[3];
  const double a = p_.a, b = p_.b, gamma = p_.gamma, kappa = p_.kappa;
  Jacobian j;
  // Rows: dv1, dv2, dS11, dS12; columns: v1, v2, S11, S12.
  j << gamma - 3 * v1 * v1 - v2 * v2 - a * s11, -2 * v1 * v2 - a * s12, -a * v1, -a * v2,
      -2 * v1 * v2 - a * s12, gamma - v1 * v1 - 3 * v2 * v2 + a * s11, a * v2, -a * v1, b * v1,
      -b * v2, -kappa, 0.0, b * v2, b * v1, 0.0, -kappa;
  return j;
}

bool FullModel::isRegular(const State& y) {
  if (!std::isfinite(y[kX]) || !std::isfinite(y[kY])) return false;
  for (int i = kV1; i <= kS12; ++i) {
    // Written so that NaN fails it too.
    if (!(std::abs(y[i]) < kRunaway)) return false;
  }
  return true;
}

}  // namespace spp::model
