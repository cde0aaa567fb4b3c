#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

#include "model/forces.h"
#include "model/parameters.h"

namespace spp::model {

// The regular tensor form of eqs (1.1)-(1.2):
//   dv/dt = gamma v - |v|^2 v - a S v + F          F: the forces on v, (0, -g)
//   dS/dt = -kappa S + b (v v - |v|^2 I / 2) + Q   Q: the tensors on S, h (E E - I / 2)
// with S = [[S11, S12], [S12, -S11]] stored by its two free components, so that
// S is traceless and symmetric by construction, and the position x, dx/dt = v.
// Unlike the polar form (1.3)-(1.6), these equations are smooth at v = 0, s = 0.
class FullModel {
 public:
  static constexpr int kDim = 6;
  using State = Eigen::Matrix<double, kDim, 1>;
  enum Index { kX = 0, kY, kV1, kV2, kS11, kS12 };
  static constexpr std::array<std::string_view, kDim> kNames{"x", "y", "v1", "v2", "S11", "S12"};
  // Jacobian of the (v1, v2, S11, S12) part; the position does not feed back.
  using Jacobian = Eigen::Matrix4d;
  using Core = Eigen::Vector4d;

  explicit FullModel(const Parameters& p) : p_(p), forces_(forceTerms(p)) {}
  // With the forces given, not kForces' at p's strengths.
  FullModel(const Parameters& p, const ForceTerms& forces) : p_(p), forces_(forces) {}

  const Parameters& parameters() const { return p_; }

  void derivative(const State& y, State& dydt) const {
    const double v1 = y[kV1], v2 = y[kV2], s11 = y[kS11], s12 = y[kS12];
    const double speed2 = v1 * v1 + v2 * v2;
    const double growth = p_.gamma - speed2;
    dydt[kX] = v1;
    dydt[kY] = v2;
    dydt[kV1] = growth * v1 - p_.a * (s11 * v1 + s12 * v2) + forces_.force[0];
    dydt[kV2] = growth * v2 - p_.a * (s12 * v1 - s11 * v2) + forces_.force[1];
    dydt[kS11] = -p_.kappa * s11 + 0.5 * p_.b * (v1 * v1 - v2 * v2) + forces_.tensor[0];
    dydt[kS12] = -p_.kappa * s12 + p_.b * v1 * v2 + forces_.tensor[1];
  }

  // d(v1, v2, S11, S12)/dt at a point of (v1, v2, S11, S12).
  Core coreDerivative(const Core& c) const;
  // Its analytic Jacobian, for the stability of fixed points.
  Jacobian jacobian(const Core& c) const;

  // False once the state is not finite or has run away: the deterministic
  // equations keep |v| and |S| of order sqrt(gamma) and |b| gamma / kappa, so a
  // value beyond kRunaway means the integrator, not the physics, has failed.
  static bool isRegular(const State& y);
  static constexpr double kRunaway = 1e8;

  // Position components may grow without bound (drift); scale their error by 1.
  static constexpr bool isUnbounded(int i) { return i == kX || i == kY; }

 private:
  Parameters p_;
  ForceTerms forces_;
};

}  // namespace spp::model
