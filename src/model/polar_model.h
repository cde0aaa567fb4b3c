#pragma once

#include <Eigen/Core>
#include <cmath>

#include "model/parameters.h"

namespace spp::model {

// The polar form (1.3)-(1.6) of the paper, state (x, y, v, phi, s, theta).
// Singular at v = 0 and s = 0, so spp never integrates it for users; it exists
// to cross-check the tensor form where v, s > 0.
class PolarModel {
 public:
  static constexpr int kDim = 6;
  using State = Eigen::Matrix<double, kDim, 1>;
  enum Index { kX = 0, kY, kV, kPhi, kS, kTheta };

  explicit PolarModel(const Parameters& p) : p_(p) {}

  void derivative(const State& y, State& dydt) const {
    const double v = y[kV], phi = y[kPhi], s = y[kS], theta = y[kTheta];
    const double psi = theta - phi;
    const double c2 = std::cos(2.0 * psi), s2 = std::sin(2.0 * psi);
    dydt[kX] = v * std::cos(phi);
    dydt[kY] = v * std::sin(phi);
    dydt[kV] = p_.gamma * v - v * v * v - 0.5 * p_.a * s * v * c2 - p_.g * std::sin(phi);
    dydt[kPhi] = -0.5 * p_.a * s * s2 - p_.g / v * std::cos(phi);
    dydt[kS] = -p_.kappa * s + p_.b * v * v * c2 + p_.h * std::cos(2.0 * theta);
    dydt[kTheta] = -p_.b / (2.0 * s) * v * v * s2 - p_.h / (2.0 * s) * std::sin(2.0 * theta);
  }

  static bool isRegular(const State& y) { return y.allFinite(); }
  static constexpr bool isUnbounded(int i) { return i != kV && i != kS; }

 private:
  Parameters p_;
};

}  // namespace spp::model
